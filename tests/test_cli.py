"""The `alc` command (alc/cli.py) through typer's CliRunner, and the emitted
programs of the shipped domains through clingo's Python API."""

from __future__ import annotations

import hashlib
import json
import re
from pathlib import Path

import clingo
import pytest
from typer.testing import CliRunner

from alc.cli import app
from alc.pipeline import compile_files

from blocks_oracle import TABLE, shortest_plans as oracle_plans
from helpers import BLOCKS, RESTAURANT, SHIPPED, write

RETURN_DISH = RESTAURANT.parent / "return_dish.al"
EXPECTED_PLAN = ["move(rob1,a2)", "move(rob1,d2)", "open(rob1,d2)", "move(rob1,a3)",
                 "putdown(rob1,ds1)"]
STEP_LINE = re.compile(r"^\s+(\d+)\s+(\S.*)$")


def run(*args) -> "Result":
    # typer 0.29's runner keeps stdout and stderr apart (result.stdout, result.stderr)
    # and also gives both interleaved (result.output).
    result = CliRunner().invoke(app, [str(a) for a in args])
    assert "Traceback" not in result.output
    if result.exception is not None:
        assert isinstance(result.exception, SystemExit), repr(result.exception)
    return result


def steps(stdout: str) -> list[tuple[int, str]]:
    return [(int(m[1]), m[2]) for m in map(STEP_LINE.match, stdout.splitlines()) if m]


def sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


# --- alc compile ---------------------------------------------------------------

def test_compile_writes_program_and_manifest(tmp_path):
    out = tmp_path / "out"
    result = run("compile", RESTAURANT, RETURN_DISH, "-o", out)
    assert result.exit_code == 0, result.output
    lp, scenario_lp, manifest_path = out / "restaurant.lp", out / "return_dish.lp", out / "restaurant.json"
    assert lp.is_file() and scenario_lp.is_file() and manifest_path.is_file()
    assert result.stdout.split() == ["wrote", str(lp), "wrote", str(scenario_lp), "wrote", str(manifest_path)]
    manifest = json.loads(manifest_path.read_text(encoding="utf-8"))
    assert manifest["format"] == "alc-manifest"
    assert isinstance(manifest["version"], str) and manifest["version"]
    assert manifest["source"]["sha256"] == sha256(RESTAURANT)
    assert manifest["program"]["sha256"] == sha256(lp)
    assert {p["name"] for p in manifest["program"]["parts"]} >= {"base", "step", "check"}
    signature = manifest["signature"]
    assert {"sorts", "statics", "fluents", "actions"} <= set(signature)
    assert "has_location" in {f["name"] for f in signature["fluents"]}
    assert {"name": "move", "kind": "agent", "args": ["robot", "location"]} in signature["actions"]
    area = next(s for s in signature["sorts"] if s["name"] == "area")
    assert set(area["parents"]) == {"location", "place"}
    assert isinstance(manifest["source_map"], list)
    assert manifest["scenario"]["source"]["sha256"] == sha256(RETURN_DISH)
    assert manifest["scenario"]["program"]["sha256"] == sha256(scenario_lp)


def test_compile_domain_alone(tmp_path):
    result = run("compile", BLOCKS, "-o", tmp_path, "--format", "json")
    assert result.exit_code == 0, result.output
    written = json.loads(result.stdout)["written"]
    assert [Path(p).name for p in written] == ["blocks.lp", "blocks.json"]
    assert json.loads((tmp_path / "blocks.json").read_text())["scenario"] is None


def test_compile_is_deterministic(tmp_path):
    outputs = []
    for name in ("first", "second"):
        folder = tmp_path / name
        assert run("compile", RESTAURANT, RETURN_DISH, "-o", folder).exit_code == 0
        outputs.append({p.name: p.read_bytes() for p in sorted(folder.iterdir())})
    assert sorted(outputs[0]) == ["restaurant.json", "restaurant.lp", "return_dish.lp"]
    assert outputs[0] == outputs[1]


def _check_source_map(folder: Path, domain_text: str) -> None:
    manifest = json.loads((folder / "restaurant.json").read_text(encoding="utf-8"))
    program = (folder / "restaurant.lp").read_text(encoding="utf-8").splitlines()
    source = domain_text.splitlines()
    assert manifest["source_map"], "the manifest's source map is empty"
    for entry in manifest["source_map"]:
        first, last = entry["lines"]
        assert 1 <= first <= last <= len(program)
        span = entry["span"]
        assert span["path"] == "restaurant.al"
        assert 1 <= span["line"] <= len(source)
    # the uniqueness law of the restaurant is mapped to its own line
    line = next(i for i, text in enumerate(source, 1) if text.strip().startswith("-has_location(Th, L2)"))
    mapped = [e for e in manifest["source_map"] if e["span"]["line"] == line]
    assert mapped
    first, last = mapped[0]["lines"]
    rules = program[first - 1:last]
    assert any(rule.startswith("-alc_holds_has_location(Th, L2, alc_t)") for rule in rules)


def test_source_map_with_file_names(tmp_path, monkeypatch):
    monkeypatch.chdir(RESTAURANT.parent)
    assert run("compile", "restaurant.al", "return_dish.al", "-o", tmp_path).exit_code == 0
    _check_source_map(tmp_path, RESTAURANT.read_text(encoding="utf-8"))


def test_source_map_with_paths(tmp_path):
    assert run("compile", RESTAURANT, RETURN_DISH, "-o", tmp_path).exit_code == 0
    _check_source_map(tmp_path, RESTAURANT.read_text(encoding="utf-8"))


# --- alc plan --------------------------------------------------------------------

def test_plan_return_dish():
    result = run("plan", RESTAURANT, RETURN_DISH)
    assert result.exit_code == 0, result.output
    assert steps(result.stdout) == list(enumerate(EXPECTED_PLAN))
    assert result.stdout.startswith("plan of 5 steps from step 0")
    assert result.stderr == ""


def test_plan_return_dish_json():
    result = run("plan", RESTAURANT, RETURN_DISH, "--format", "json")
    assert result.exit_code == 0, result.output
    answer = json.loads(result.stdout)
    assert answer["status"] == "found"
    assert answer["length"] == 5
    assert answer["plan"] == [{"step": i, "actions": [a]} for i, a in enumerate(EXPECTED_PLAN)]
    assert set(answer["timing"]) == {"ground_seconds", "solve_seconds"}
    assert all(isinstance(v, (int, float)) and v >= 0 for v in answer["timing"].values())


def test_plan_too_short_a_horizon():
    result = run("plan", RESTAURANT, RETURN_DISH, "--max-steps", "3")
    assert result.exit_code == 1
    assert "no plan of at most 3 steps" in result.stderr
    assert steps(result.stdout) == []
    answer = json.loads(run("plan", RESTAURANT, RETURN_DISH, "--max-steps", "3", "--format", "json").stdout)
    assert answer["status"] == "no-plan" and answer["plan"] is None


def test_plan_goal_already_holds():
    result = run("plan", BLOCKS, BLOCKS.parent / "solved4.al", "--format", "json")
    assert result.exit_code == 0
    answer = json.loads(result.stdout)
    assert answer["status"] == "found" and answer["length"] == 0 and answer["plan"] == []


def test_plan_without_a_goal(tmp_path):
    scenario = write(tmp_path, "nogoal.al", """
        initially
          has_location(rob1, a1).
        """)
    result = run("plan", RESTAURANT, scenario)
    assert result.exit_code == 1
    assert "P101" in result.stderr
    result = run("plan", RESTAURANT, scenario, "--format", "json")
    assert result.exit_code == 1
    assert [d["code"] for d in json.loads(result.stdout)] == ["P101"]


# --- alc plan --all, against shortest plans counted here by breadth-first search ---

# name -> (initial on-map, bottom first per tower; goal pairs)
ALL_INSTANCES = {
    # the Sussman anomaly with a spare block: c may go to the table or onto d
    "sussman_spare": (["a c", "b", "d"], [("a", "b"), ("b", "c")]),
    # three towers of two: unstack the tops in any order
    "three_tops": (["a b", "c d", "e f"], [("b", TABLE), ("d", TABLE), ("f", TABLE)]),
    # a single shortest plan
    "tower3": (["b3 b2 b1"], [("b1", TABLE), ("b2", "b1"), ("b3", "b2")]),
}


def _initial(towers: list[str]) -> dict[str, str]:
    on = {}
    for tower in towers:
        below = TABLE
        for block in tower.split():
            on[block] = below
            below = block
    return on


def _scenario_text(towers: list[str], goal) -> str:
    on = _initial(towers)
    lines = ["objects", f"  {', '.join(sorted(on))} : block.", "initially"]
    lines += [f"  on({b}, {l})." for b, l in sorted(on.items())]
    lines += ["goal", "  " + ", ".join(f"on({b}, {l})" for b, l in goal) + "."]
    return "\n".join(lines) + "\n"


def shortest_plans(towers: list[str], goal) -> list[tuple[str, ...]]:
    return oracle_plans(_initial(towers), goal)


def test_breadth_first_oracle():
    assert len(shortest_plans(*ALL_INSTANCES["three_tops"])) == 6
    assert sorted(shortest_plans(*ALL_INSTANCES["sussman_spare"])) == [
        ("put(c,d)", "put(b,c)", "put(a,b)"), ("put(c,tab)", "put(b,c)", "put(a,b)")]


@pytest.mark.parametrize("name", sorted(ALL_INSTANCES))
def test_plan_all_lists_every_shortest_plan_once(tmp_path, name):
    towers, goal = ALL_INSTANCES[name]
    expected = shortest_plans(towers, goal)
    scenario = tmp_path / f"{name}.al"
    scenario.write_text(_scenario_text(towers, goal), encoding="utf-8")

    result = run("plan", BLOCKS, scenario, "--all", "--format", "json")
    assert result.exit_code == 0, result.output
    answer = json.loads(result.stdout)
    assert answer["length"] == len(expected[0])
    plans = [tuple(a for step in plan for a in step["actions"]) for plan in answer["plans"]]
    for plan in answer["plans"]:
        assert [step["step"] for step in plan] == list(range(len(plan)))
        assert all(len(step["actions"]) == 1 for step in plan)
    assert len(plans) == len(set(plans)), "a plan is listed twice"
    assert sorted(plans) == sorted(expected)

    text = run("plan", BLOCKS, scenario, "--all")
    assert text.exit_code == 0
    if len(expected) > 1:
        assert f": {len(expected)} distinct" in text.stdout.splitlines()[0]
        assert text.stdout.count("\nplan ") == len(expected)
    else:
        assert steps(text.stdout) == list(enumerate(expected[0]))


# --- bad input: exit codes and located diagnostics --------------------------------------

def test_bad_file_gives_located_diagnostics(tmp_path):
    domain = write(tmp_path, "bad.al", """
        sorts
          thing.
        fluents
          basic at(plaec).
        actions
          agent go(thing).
        laws
          go(X) causes att(X).
        """)
    scenario = write(tmp_path, "goal.al", "goal\n  -at(X).\n")
    for command in (["compile", domain, "-o", tmp_path / "out"], ["plan", domain, scenario]):
        result = run(*command)
        assert result.exit_code == 1
        assert f"{domain}:4:12: C101 " in result.stderr
        assert f"{domain}:8:16: C103 " in result.stderr
        assert "alc: 2 error(s)" in result.stderr
        assert result.stdout == ""
    assert not (tmp_path / "out").exists()


def test_bad_file_json_diagnostics(tmp_path):
    domain = write(tmp_path, "bad.al", "sorts\n  thing.\nobjects\n  x : thng.\n")
    result = run("compile", domain, "-o", tmp_path / "out", "--format", "json")
    assert result.exit_code == 1
    [diagnostic] = json.loads(result.stdout)
    assert diagnostic["code"] == "C101"
    assert diagnostic["filename"] == str(domain)
    assert diagnostic["location"] == {"row": 4, "column": 7}
    assert diagnostic["help"] == "did you mean `thing`?"


def test_syntax_error_is_located(tmp_path):
    domain = write(tmp_path, "broken.al", "sorts\n  thing\nobjects\n  x : thing.\n")
    result = run("compile", domain, "-o", tmp_path / "out")
    assert result.exit_code == 1
    assert re.search(rf"^{re.escape(str(domain))}:\d+:\d+: S1\d\d ", result.stderr, re.M)


def test_file_that_is_not_utf8(tmp_path):
    domain = tmp_path / "latin1.al"
    domain.write_bytes(b"sorts\n  caf\xe9.\n")
    result = run("compile", domain, "-o", tmp_path / "out")
    assert result.exit_code == 1
    assert f"{domain}:2:6: S107 " in result.stderr


def test_scenario_error_is_located_in_the_scenario(tmp_path):
    scenario = write(tmp_path, "typo.al", """
        initially
          has_location(rob1, a9).
        goal
          has_location(ds1, a3).
        """)
    result = run("plan", RESTAURANT, scenario)
    assert result.exit_code == 1
    assert f"{scenario}:2:22: C105 " in result.stderr


def test_missing_file_is_a_usage_error(tmp_path):
    assert run("compile", tmp_path / "missing.al").exit_code == 2
    assert run("plan", RESTAURANT, tmp_path / "missing.al").exit_code == 2


@pytest.mark.parametrize("args", [
    ["compile", RESTAURANT, "--bogus"],
    ["plan", RESTAURANT, RETURN_DISH, "--max-steps", "many"],
    ["plan", RESTAURANT, RETURN_DISH, "--max-steps", "-1"],
    ["plan", RESTAURANT, RETURN_DISH, "--format", "yaml"],
    ["plan", RESTAURANT],
    ["frobnicate"],
])
def test_wrong_usage_exits_2(args):
    assert run(*args).exit_code == 2


# --- the emitted programs are accepted by clingo ---------------------------------------

# Informational messages only: an atom that no rule derives (hpd/2 when there is no
# history, say). Anything else (parse errors, unsafe or global variables, undefined
# operations) fails the test.
ALLOWED_MESSAGES = {clingo.MessageCode.AtomUndefined}


@pytest.mark.parametrize("domain, scenario", SHIPPED,
                         ids=[f"{d.stem}+{s.stem if s else '-'}" for d, s in SHIPPED])
def test_clingo_accepts_the_emitted_program(domain, scenario):
    compiled = compile_files(domain, scenario)
    messages = []
    control = clingo.Control(["--warn=all"], logger=lambda code, text: messages.append((code, text)))
    for text in compiled.programs():
        control.add("base", [], text)
    control.ground([("base", [])])
    for t in range(4):
        # diagnose(t): histories such as locked_door's need an exogenous action
        control.ground([(part, [clingo.Number(t)]) for part in
                        ("step", "history", "diagnose", "cardinality", "check", "interface") + ("initial",) * (t == 0)])
    bad = [text for code, text in messages if code not in ALLOWED_MESSAGES]
    assert bad == []
    if scenario is not None:
        # the history alone (no query assigned) is consistent
        assert control.solve().satisfiable


def test_every_file_under_domains_is_exercised():
    shipped = {d for d, _ in SHIPPED} | {s for _, s in SHIPPED if s is not None}
    on_disk = set((RESTAURANT.parent.parent).glob("*/*.al"))
    assert on_disk == shipped, f"not in tests/helpers.py SHIPPED: {sorted(on_disk - shipped)}"


def test_compile_refuses_to_overwrite_the_domain_program_with_the_scenario(tmp_path):
    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    domain = tmp_path / "a" / "x.al"
    scenario = tmp_path / "b" / "x.al"
    domain.write_text((BLOCKS).read_text(encoding="utf-8"), encoding="utf-8")
    scenario.write_text((BLOCKS.parent / "sussman.al").read_text(encoding="utf-8"), encoding="utf-8")
    result = run("compile", domain, scenario, "-o", tmp_path / "out")
    assert result.exit_code == 2
    assert "overwrite" in result.stderr
    assert not (tmp_path / "out" / "x.lp").exists()


def test_a_command_with_its_output_closed_still_works(tmp_path):
    # With a descriptor closed at start (`alc ... >&-`), Python has no stream for
    # it; alc writes its files and leaves with its own exit code, no traceback.
    import os
    import subprocess
    import sys

    out = tmp_path / "out"
    for closed in (1, 2):
        done = subprocess.run([sys.executable, "-m", "alc", "compile", str(BLOCKS), "-o", str(out)],
                              preexec_fn=lambda: os.close(closed), capture_output=False,
                              stdout=None if closed == 1 else subprocess.PIPE,
                              stderr=None if closed == 2 else subprocess.PIPE, text=True)
        assert done.returncode == 0, done
        assert "Traceback" not in ((done.stdout or "") + (done.stderr or ""))
        assert (out / "blocks.lp").exists() and (out / "blocks.json").exists()


def test_running_out_of_memory_is_said_so_not_reported_as_a_bug():
    # clingo's bad_alloc reaches Python as MemoryError: exit 1 with a plain message.
    import subprocess
    import sys
    script = ("import sys, alc.cli as cli\n"
              "def exhausted(*args, **kwargs):\n    raise MemoryError('bad_alloc')\n"
              "cli.compile_files = exhausted\n"
              f"sys.argv = ['alc', 'compile', {str(RESTAURANT)!r}, '-o', 'unused']\n"
              "cli.main()\n")
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=60)
    assert done.returncode == 1
    assert done.stderr.startswith("alc: out of memory") and "internal error" not in done.stderr
    assert "Traceback" not in done.stderr
