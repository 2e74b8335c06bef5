"""The mixed loop end to end: `alc run` and alc.runtime.run on the shipped worlds.

Example 1 (a door locked while the robot approaches), Example 2 (an object whose
class only a closer look settles), a noisy delivery over many seeds, determinism,
the journal surviving a SIGKILL, and bad input."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import pytest
from typer.testing import CliRunner

from alc import runtime
from alc.cli import app
from alc.runtime.world import SimulatedWorld

from helpers import ROOT

RESTAURANT = ROOT / "domains" / "restaurant"
WORLDS = RESTAURANT / "worlds"


def compile_to(folder: Path, scenario: str, *options: str) -> Path:
    result = CliRunner().invoke(app, ["compile", str(RESTAURANT / "restaurant.al"), str(RESTAURANT / scenario),
                                      "-o", str(folder), *options])
    assert result.exit_code == 0, result.output
    return folder / "restaurant.json"


@pytest.fixture(scope="module")
def return_dish(tmp_path_factory) -> Path:
    return compile_to(tmp_path_factory.mktemp("rd"), "return_dish.al")


@pytest.fixture(scope="module")
def calibrated(tmp_path_factory) -> Path:
    """Example 1's task, compiled with the noisy world's sensor and motion model:
    the agent knows its sensors, as the paper's robot learnt them in training."""
    return compile_to(tmp_path_factory.mktemp("rdn"), "return_dish.al",
                      "--calibration", str(RESTAURANT / "calibrations" / "noisy.json"))


@pytest.fixture(scope="module")
def scene_delivery(tmp_path_factory) -> Path:
    return compile_to(tmp_path_factory.mktemp("sd"), "scene_delivery.al")


def events_of(output: str) -> list[dict]:
    return [json.loads(line) for line in output.splitlines() if line.startswith("{")]


def without_timings(events: list[dict]) -> list[dict]:
    def strip(value):
        if isinstance(value, dict):
            return {k: strip(v) for k, v in value.items() if k != "wall" and not k.endswith("_seconds")}
        if isinstance(value, list):
            return [strip(v) for v in value]
        return value
    return [strip(e) for e in events]


# --- Example 1 -----------------------------------------------------------------------------

def test_example_1_door_locked_while_the_robot_approaches(return_dish):
    result = CliRunner().invoke(app, ["run", str(return_dish), "--world", str(WORLDS / "locked_door.toml"),
                                      "--seed", "7", "--format", "json"])
    assert result.exit_code == 0, result.output
    events = events_of(result.output)
    kinds = [e["event"] for e in events]
    first = next(e for e in events if e["event"] == "plan")
    assert first["actions"] == ["move(rob1,a2)", "move(rob1,d2)", "open(rob1,d2)", "move(rob1,a3)",
                                "putdown(rob1,ds1)"]
    opens = [i for i, e in enumerate(events) if e["event"] == "execute" and e["action"] == "open(rob1,d2)"]
    assert opens and events[opens[0]]["step"] == 2
    # The belief that d2 is open falls and its complement crosses 0.85: committed.
    commit = next(e for e in events if e["event"] == "commit" and "obs(is_open(d2),false,3)." in e["facts"])
    inconsistent = kinds.index("inconsistent")
    assert events.index(commit) < inconsistent
    explanation = events[kinds.index("explanation")]
    assert explanation["chosen"][0].startswith("lock(d2) at step")
    assert {tuple(a) for a in explanation["alternatives"]} == {("lock(d2) at step 0",), ("lock(d2) at step 1",)}
    replan = next(e for e in events if e["event"] == "plan" and e["replan"])
    assert replan["actions"][0] == "ask_unlock(rob1,d2)"
    stop = events[-1]
    assert stop["event"] == "stop" and stop["outcome"] == "reached" and stop["goal_in_world"] is True


def test_example_1_as_text_reads_as_the_paper_trace(return_dish):
    result = CliRunner().invoke(app, ["run", str(return_dish), "--world", str(WORLDS / "locked_door.toml"),
                                      "--seed", "7"])
    assert result.exit_code == 0, result.output
    text = result.output
    for expected in ("plan: move(rob1,a2), move(rob1,d2), open(rob1,d2), move(rob1,a3), putdown(rob1,ds1)",
                     "commit obs(is_open(d2),false,3).", "inconsistent", "explained by lock(d2)",
                     "replan", "ask_unlock(rob1,d2)", "reached", "the goal in the world: holds"):
        assert expected in text, (expected, text)


def test_the_api_runs_the_same_loop(return_dish):
    artifact = runtime.load(return_dish)
    world = SimulatedWorld.from_file(artifact, WORLDS / "locked_door.toml", seed=7)
    seen = []
    trace = runtime.run(runtime.Agent(artifact, policy="mixed"), world, max_steps=60, on_event=seen.append)
    assert trace.outcome == "reached" and trace.goal_in_world is True
    assert world.holds("has_location(ds1,a3)") and not world.holds("in_hand(rob1,ds1)")
    assert [e.kind for e in seen][0] == "start" and seen[-1].kind == "stop"
    assert trace.metrics.diagnoses == 1 and trace.metrics.replans >= 1 and trace.metrics.wrong_commits == 0


# --- Example 2 -----------------------------------------------------------------------------

def test_example_2_far_two_classes_near_a_table(scene_delivery):
    artifact = runtime.load(scene_delivery)
    world = SimulatedWorld.from_file(artifact, WORLDS / "scene.toml", seed=3)
    events = []
    trace = runtime.run(runtime.Agent(artifact), world, on_event=events.append)
    assert trace.outcome == "reached" and trace.goal_in_world is True
    explanations = [e.data["alternatives"] for e in events if e.kind == "explanation"]
    assert explanations, "no explanation of the scene was given"
    classes = [sorted(item for items in alternatives for item in items if "is_a(ob1" in item)
               for alternatives in explanations]
    assert ["is_a(ob1,chair) (by classify)", "is_a(ob1,table) (by classify)"] in classes
    assert classes[-1] == ["is_a(ob1,table) (by classify)"]
    far = classes.index(["is_a(ob1,chair) (by classify)", "is_a(ob1,table) (by classify)"])
    assert far < len(classes) - 1
    wheels = [e for e in events if e.kind == "commit" and any("has_wheels(ob1,4),true" in f for f in e.data["facts"])]
    assert wheels, "the wheels were never committed"


# --- noise ---------------------------------------------------------------------------------

def _noisy(arguments) -> tuple[str, bool | None, int, int]:
    artifact_path, seed = arguments
    artifact = runtime.load(artifact_path)
    world = SimulatedWorld.from_file(artifact, WORLDS / "noisy_delivery.toml", seed=seed)
    trace = runtime.run(runtime.Agent(artifact), world, max_steps=40)
    return trace.outcome, trace.goal_in_world, trace.metrics.commits, trace.metrics.wrong_commits


def test_noisy_delivery_over_50_seeds(calibrated, capsys):
    with ProcessPoolExecutor(max_workers=min(4, os.cpu_count() or 1)) as pool:
        results = list(pool.map(_noisy, [(str(calibrated), seed) for seed in range(50)]))
    reached = sum(1 for _, goal, _, _ in results if goal)
    commits = sum(c for _, _, c, _ in results)
    wrong = sum(w for _, _, _, w in results)
    with capsys.disabled():
        print(f"\nnoisy delivery: goal in the world in {reached}/50 runs; {wrong} of {commits} commits wrong")
    assert reached >= 48                      # at least 95%
    assert wrong <= 0.05 * commits


# --- determinism ---------------------------------------------------------------------------

def _run_json(artifact: Path, world: str, seed: int) -> list[dict]:
    result = subprocess.run([sys.executable, "-m", "alc", "run", str(artifact), "--world", str(WORLDS / world),
                             "--seed", str(seed), "--format", "json"], capture_output=True, text=True, cwd=ROOT)
    assert result.returncode in (0, 1), result.stderr
    return without_timings(events_of(result.stdout))


def test_the_same_seed_gives_the_same_trace_in_any_process(return_dish):
    first = _run_json(return_dish, "noisy_delivery.toml", 11)
    again = _run_json(return_dish, "noisy_delivery.toml", 11)
    other = _run_json(return_dish, "noisy_delivery.toml", 12)
    assert first == again
    assert first != other


# --- the journal ---------------------------------------------------------------------------

def test_a_run_killed_midway_resumes_to_the_same_history(return_dish, tmp_path):
    command = [sys.executable, "-m", "alc", "run", str(return_dish), "--world",
               str(WORLDS / "noisy_delivery.toml"), "--seed", "5", "--format", "json"]
    whole = tmp_path / "whole.jsonl"
    subprocess.run(command + ["--journal", str(whole)], capture_output=True, text=True, cwd=ROOT, check=False)
    final = json.loads(whole.read_text().splitlines()[-1])
    assert final["event"] == "stop"

    cut = tmp_path / "cut.jsonl"
    process = subprocess.Popen(command + ["--journal", str(cut)], stdout=subprocess.DEVNULL,
                               stderr=subprocess.DEVNULL, cwd=ROOT)
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:   # kill it after its second checkpoint
        if cut.exists() and cut.read_text().count('"event": "checkpoint"') >= 2:
            break
        time.sleep(0.01)
    process.send_signal(signal.SIGKILL)
    process.wait()
    lines = cut.read_text().splitlines()
    assert json.loads(lines[-1])["event"] != "stop" if lines[-1].startswith("{") and lines[-1].endswith("}") \
        else True
    resumed = subprocess.run(command + ["--resume", str(cut)], capture_output=True, text=True, cwd=ROOT)
    assert resumed.returncode in (0, 1), resumed.stderr
    ended = [json.loads(line) for line in cut.read_text().splitlines()]
    assert ended[-1]["event"] == "stop"
    assert any(e["event"] == "resume" for e in ended)

    def last_history(events):
        state = [e for e in events if e["event"] == "checkpoint"][-1]["state"]
        return state["records"], state["assumed"]
    assert last_history(ended) == last_history([json.loads(line) for line in whole.read_text().splitlines()])
    assert ended[-1]["outcome"] == final["outcome"] and ended[-1]["goal_in_world"] == final["goal_in_world"]


def test_a_finished_or_foreign_journal_is_refused(return_dish, tmp_path):
    journal = tmp_path / "run.jsonl"
    arguments = ["run", str(return_dish), "--world", str(WORLDS / "locked_door.toml"), "--seed", "7"]
    assert CliRunner().invoke(app, arguments + ["--journal", str(journal)]).exit_code == 0
    ended = CliRunner().invoke(app, arguments + ["--resume", str(journal)])
    assert ended.exit_code == 1 and "R105" in ended.output
    lines = journal.read_text().splitlines()
    journal.write_text("\n".join(lines[:6]) + "\n")
    other = CliRunner().invoke(app, arguments[:-1] + ["8", "--resume", str(journal)])
    assert other.exit_code == 1 and "R105" in other.output and "seed" in other.output


# --- bad input -----------------------------------------------------------------------------

def test_bad_world_files_are_located_diagnostics(return_dish, tmp_path):
    misspelt = tmp_path / "misspelt.toml"
    misspelt.write_text('[initial]\ntrue = ["is_opn(d2)"]\n')
    result = CliRunner().invoke(app, ["run", str(return_dish), "--world", str(misspelt)])
    assert result.exit_code == 1 and "misspelt.toml:2:" in result.output and "Traceback" not in result.output
    probability = tmp_path / "p.toml"
    probability.write_text("[sensing]\ndefault = { p_seen_if_true = 1.5 }\n")
    result = CliRunner().invoke(app, ["run", str(return_dish), "--world", str(probability)])
    assert result.exit_code == 1 and "p.toml:2:" in result.output


def test_a_goal_no_plan_reaches_ends_with_no_plan(tmp_path):
    scenario = tmp_path / "unreachable.al"
    scenario.write_text((RESTAURANT / "return_dish.al").read_text().replace(
        "has_location(ds1, a3), -in_hand(rob1, ds1).", "has_location(ds1, a3), in_hand(rob1, ds1), "
        "-has_location(rob1, a3)."))
    result = CliRunner().invoke(app, ["compile", str(RESTAURANT / "restaurant.al"), str(scenario),
                                      "-o", str(tmp_path / "out")])
    assert result.exit_code == 0, result.output
    run = CliRunner().invoke(app, ["run", str(tmp_path / "out" / "restaurant.json"), "--horizon", "8"])
    assert run.exit_code == 1 and "no-plan" in run.output


def test_an_artifact_of_another_major_version_or_tampered_is_refused(return_dish, tmp_path):
    folder = tmp_path / "copy"
    folder.mkdir()
    for path in return_dish.parent.iterdir():
        (folder / path.name).write_bytes(path.read_bytes())
    data = json.loads((folder / "restaurant.json").read_text())
    data["version"] = "2.0"
    (folder / "other.json").write_text(json.dumps(data))
    result = CliRunner().invoke(app, ["run", str(folder / "other.json")])
    assert result.exit_code == 1 and "R104" in result.output and "version 2.0" in result.output
    with open(folder / "restaurant.lp", "a") as program:
        program.write("goal(0).\n")
    result = CliRunner().invoke(app, ["run", str(folder / "restaurant.json")])
    assert result.exit_code == 1 and "R104" in result.output and "sha256" in result.output


def test_a_guest_who_walked_away_is_searched_for_and_seated(tmp_path):
    artifact = runtime.load(compile_to(tmp_path, "seat_guest.al"))
    world = SimulatedWorld.from_file(artifact, WORLDS / "seat_moved.toml", seed=1)
    events = []
    trace = runtime.run(runtime.Agent(artifact), world, on_event=events.append)
    assert trace.outcome == "reached" and trace.goal_in_world is True
    chosen = [e.data["chosen"] for e in events if e.kind == "explanation"]
    # Not where it searched first: the guest is assumed elsewhere, never at the
    # table's own place (which would end the run on an assumption).
    assert chosen and all("move_person(p1,a2)" not in " ".join(c) for c in chosen)
    assert world.holds("has_location(p1,a2)")


@pytest.mark.parametrize("policy", ["asp", "prob"])
def test_the_baselines_run_example_1(return_dish, policy, tmp_path):
    """With sensors that never err: ASP-only takes every reading as true, and one
    false reading among the six a move looks for ends its run (as it does with
    the calibration's sensors, seed 7), which the experiment measures."""
    artifact = runtime.load(return_dish)
    exact = tmp_path / "exact.toml"
    exact.write_text((WORLDS / "locked_door.toml").read_text()
                     + "\n[sensing]\ndefault = { p_seen_if_true = 1.0, p_seen_if_false = 0.0 }\n")
    world = SimulatedWorld.from_file(artifact, exact, seed=7)
    events = []
    trace = runtime.run(runtime.make_agent(artifact, policy), world, on_event=events.append)
    assert trace.outcome == "reached" and trace.goal_in_world is True
    kinds = {e.kind for e in events}
    if policy == "prob":
        # No ASP: no plan, no commit, no diagnosis; a choice per action, on a belief
        # over every basic fluent (each look asks for all of them).
        assert not kinds & {"plan", "commit", "explanation"} and "choose" in kinds
        looks = [e for e in events if e.kind == "look"]
        assert all(len(e.data["atoms"]) == len(looks[0].data["atoms"]) for e in looks)
        assert "locked(d2)" in looks[0].data["atoms"] and "has_location(t2,a4)" in looks[0].data["atoms"]
    else:
        assert "explanation" in kinds and trace.metrics.looks == trace.metrics.actions


def test_the_greedy_agent_finds_a_guest_who_walked_away(tmp_path):
    artifact = runtime.load(compile_to(tmp_path, "seat_guest.al"))
    world = SimulatedWorld.from_file(artifact, WORLDS / "seat_moved.toml", seed=1)
    trace = runtime.run(runtime.make_agent(artifact, "prob"), world)
    assert trace.outcome == "reached" and trace.goal_in_world is True


def test_a_time_limit_ends_the_run_with_its_own_code(return_dish):
    result = CliRunner().invoke(app, ["run", str(return_dish), "--time-limit", "0.001", "--format", "json"])
    assert result.exit_code == 3, result.output
    assert events_of(result.output)[-1]["outcome"] == "time-limit"


# --- what a review found --------------------------------------------------------------------

def test_a_refused_resume_leaves_the_journal_as_it_was(return_dish, tmp_path):
    journal = tmp_path / "run.jsonl"
    arguments = ["run", str(return_dish), "--world", str(WORLDS / "locked_door.toml"), "--seed", "7"]
    assert CliRunner().invoke(app, arguments + ["--journal", str(journal)]).exit_code == 0
    lines = journal.read_text().splitlines()
    cut = [i for i, line in enumerate(lines) if '"checkpoint"' in line][1] + 3
    journal.write_text("\n".join(lines[:cut]) + "\n")
    before = journal.read_text()
    noisy = ["run", str(return_dish), "--world", str(WORLDS / "noisy_delivery.toml"), "--seed", "7"]
    refused = CliRunner().invoke(app, noisy + ["--resume", str(journal)])
    assert refused.exit_code == 1 and "R105" in refused.output
    assert journal.read_text() == before


def test_a_journal_that_holds_a_run_is_not_appended_to(return_dish, tmp_path):
    journal = tmp_path / "run.jsonl"
    arguments = ["run", str(return_dish), "--world", str(WORLDS / "locked_door.toml"), "--seed", "7"]
    assert CliRunner().invoke(app, arguments + ["--journal", str(journal)]).exit_code == 0
    before = journal.read_text()
    again = CliRunner().invoke(app, arguments + ["--journal", str(journal)])
    assert again.exit_code == 1 and "R105" in again.output and journal.read_text() == before


def test_a_goal_that_only_may_hold_is_not_taken_as_reached(tmp_path):
    scenario = tmp_path / "unknown_guest.al"
    scenario.write_text((RESTAURANT / "seat_guest.al").read_text().replace("  has_location(p1, a1).\n", ""))
    artifact = runtime.load(compile_to(tmp_path / "out", str(scenario)))
    world_file = tmp_path / "world.toml"
    world_file.write_text('[initial]\ntrue = ["has_location(p1,a1)"]\n[motion]\ndefault = { p_fail = 0.0 }\n')
    trace = runtime.run(runtime.Agent(artifact), SimulatedWorld.from_file(artifact, world_file, seed=1))
    assert trace.metrics.actions > 0 and trace.outcome == "reached" and trace.goal_in_world is True


def test_a_scene_reading_is_not_committed_alone(scene_delivery, tmp_path):
    """A far view that shows, besides the truth, a colour and a size ob1 does not
    have: each is seen one time in ten, and must not be committed on one sighting.
    (On one sighting, 6 of 10 seeds committed a wrong reading; two sightings in a
    row, one time in a hundred, still can.)"""
    noisy = tmp_path / "scene_noise.toml"
    noisy.write_text((WORLDS / "scene.toml").read_text().replace(
        'atoms = ["has_size(ob1,medium)", "has_color(ob1,white)"]',
        'atoms = ["has_size(ob1,medium)", "has_color(ob1,white)", "has_color(ob1,brown)", "has_size(ob1,small)"]'))
    artifact = runtime.load(scene_delivery)
    wrong = 0
    for seed in range(1, 7):
        trace = runtime.run(runtime.Agent(artifact), SimulatedWorld.from_file(artifact, noisy, seed=seed))
        wrong += trace.metrics.wrong_commits
    assert wrong <= 1


def test_a_scenario_with_a_history_is_refused_in_the_simulator(tmp_path):
    artifact = compile_to(tmp_path, "locked_door.al")
    result = CliRunner().invoke(app, ["run", str(artifact)])
    assert result.exit_code == 1 and "R106" in result.output


def test_the_world_files_seed_is_used_without_seed(return_dish, tmp_path):
    seeded = tmp_path / "seeded.toml"
    seeded.write_text("seed = 5\n" + (WORLDS / "noisy_delivery.toml").read_text())
    def events(*extra):
        result = CliRunner().invoke(app, ["run", str(return_dish), "--world", str(seeded), "--format", "json",
                                          *extra])
        return without_timings(events_of(result.output))
    plain, five = events(), events("--seed", "5")
    assert plain[0]["seed"] == 5
    assert [e for e in plain if e["event"] == "look"] == [e for e in five if e["event"] == "look"]
