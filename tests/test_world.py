"""The simulated world: transitions by the domain's own laws, noise from one seed,
world files checked with located diagnostics, and the shipped worlds."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path
from types import MappingProxyType

import numpy as np
import pytest

from alc.runtime.interface import Executed, Looked, World
from alc.runtime.world import SimulatedWorld
from alc.runtime.worldfile import Exogenous, Motion, Scene, Sensing, WorldConfig, WorldError

ROOT = Path(__file__).resolve().parent.parent
RESTAURANT = ROOT / "domains" / "restaurant"
WORLDS = RESTAURANT / "worlds"
PLAN = ["move(rob1,a2)", "move(rob1,d2)", "open(rob1,d2)", "move(rob1,a3)", "putdown(rob1,ds1)"]
EXACT = MappingProxyType({"default": Motion(p_fail=0.0)})


def compile_to(folder: Path, domain: Path, scenario: Path | None) -> Path:
    args = [sys.executable, "-m", "alc", "compile", str(domain)] + ([str(scenario)] if scenario else [])
    result = subprocess.run(args + ["-o", str(folder)], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    return folder / f"{domain.stem}.json"


@pytest.fixture(scope="module")
def artifacts(tmp_path_factory) -> dict[str, Path]:
    scenarios = ["return_dish", "scene_delivery", "seat_guest"]
    return {s: compile_to(tmp_path_factory.mktemp(s), RESTAURANT / "restaurant.al", RESTAURANT / f"{s}.al")
            for s in scenarios}


def world(artifacts, scenario="return_dish", seed=1, **config) -> SimulatedWorld:
    config.setdefault("motion", EXACT)
    return SimulatedWorld(artifacts[scenario], WorldConfig(**config), seed)


def error_at(artifacts, tmp_path, text: str, scenario="return_dish") -> list[tuple[str, int, int]]:
    path = tmp_path / "w.toml"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(WorldError) as caught:
        SimulatedWorld.from_file(artifacts[scenario], path)
    return [(d.code, d.span.line, d.span.column) for d in caught.value.diagnostics]


# --- transitions ------------------------------------------------------------------------

def test_the_world_is_a_world_and_its_initial_state_is_the_scenarios(artifacts):
    w = world(artifacts)
    assert isinstance(w, World)
    assert {"has_location(rob1,a1)", "in_hand(rob1,ds1)", "has_location(ds1,a1)",
            "has_location(rob1,dining)", "has_wheels(t1,4)"} <= w.state
    assert "is_open(d2)" not in w.state and w.holds("connected(a2,d2)") and w.step == 0


def test_a_move_takes_the_robot_and_the_carried_dish(artifacts):
    w = world(artifacts)
    answer = w.execute("move(rob1,a2)")
    assert answer == Executed("move(rob1,a2)", 15.0)
    assert w.holds("has_location(rob1,a2)") and w.holds("has_location(ds1,a2)")
    assert not w.holds("has_location(rob1,a1)") and not w.holds("has_location(ds1,a1)")
    assert w.holds("has_location(t1,a1)") and w.step == 1 and w.time == 15.0


def test_the_whole_plan_returns_the_dish(artifacts):
    w = world(artifacts)
    for action in PLAN:
        w.execute(action)
    assert w.holds("has_location(ds1,a3)") and not w.holds("in_hand(rob1,ds1)")
    assert [h.outcome for h in w.trace] == ["done"] * 5 and w.time == 55.0


def test_the_world_is_replayable_and_the_goal_is_read_off_its_state(artifacts):
    from alc.runtime.goal import goal_holds
    from alc.runtime.manifest import load

    w = world(artifacts)
    manifest = load(artifacts["return_dish"])
    assert w.replayable and not goal_holds(manifest, w.state, w.statics)
    for action in PLAN:
        w.execute(action)
    assert goal_holds(manifest, w.state, w.statics)


def test_an_action_impossible_in_the_true_state_changes_nothing(artifacts):
    w = world(artifacts)
    before = w.state
    w.execute("move(rob1,a3)")                  # not connected to a1
    w.execute("open(rob1,d2)")                  # not at the door
    assert w.state == before and [h.outcome for h in w.trace] == ["impossible", "impossible"]
    assert w.trace[0].effect is None and w.step == 2


def test_an_unknown_action_or_atom_is_refused(artifacts):
    w = world(artifacts)
    for bad in ("fly(rob1)", "move(rob1)", "move(a1,rob1)", "lock(d2)", "-move(rob1,a2)", "3", "move(rob1,"):
        with pytest.raises(WorldError):
            w.execute(bad)
    with pytest.raises(WorldError):
        w.look(["has_locaton(rob1,a1)"])


def test_motion_failure_leaves_the_state_as_it_was(artifacts):
    w = world(artifacts, motion=MappingProxyType({"move": Motion(p_fail=1.0)}))
    before = w.state
    w.execute("move(rob1,a2)")
    assert w.state == before and w.trace[0].outcome == "failed"


def test_an_entry_takes_what_it_does_not_set_from_default(artifacts):
    motion = MappingProxyType({"default": Motion(0.3, 0.1), "move": Motion(p_fail=0.5)})
    sensing = MappingProxyType({"default": Sensing(0.7, 0.2, 2.0), "is_open": Sensing(p_seen_if_true=0.6)})
    w = world(artifacts, motion=motion, sensing=sensing)
    assert w._motion("move") == (0.5, 0.1) and w._motion("open") == (0.3, 0.1)
    assert w._sensing("is_open(d2)") == (0.6, 0.2, 2.0) and w._sensing("locked(d2)") == (0.7, 0.2, 2.0)


def test_the_default_motion_error_is_the_manifests(artifacts):
    w = SimulatedWorld(artifacts["return_dish"], None, 5)
    failures = 0
    for _ in range(400):
        w.execute("move(rob1,a2)")
        failures += w.trace[-1].outcome == "failed"
        if w.holds("has_location(rob1,a2)"):
            w.execute("move(rob1,a1)")
    assert w.trace[0].seconds == 15.0
    assert abs(failures / 400 - 0.2) < 0.06        # p_success 0.8 in the default calibration


def test_a_slip_ends_at_a_neighbour_of_the_target_where_the_move_can_go(tmp_path):
    # a triangle: from p, a move to q may slip to r (connected to q and to p), never to p
    domain = tmp_path / "tri.al"
    domain.write_text("sorts\n  place.\n  robot.\nobjects\n  p, q, r : place.\n  bot : robot.\n"
                      "statics\n  connected(place, place).\nfluents\n  basic at(robot, place).\n"
                      "actions\n  agent move(robot, place).\nlaws\n  connected(p, q). connected(q, r).\n"
                      "  connected(r, p).\n  connected(X, Y) if connected(Y, X).\n"
                      "  move(R, L) causes at(R, L).\n"
                      "  -at(R, L2) if at(R, L1), L1 != L2.\n  impossible move(R, L) if at(R, L).\n",
                      encoding="utf-8")
    scenario = tmp_path / "start.al"
    scenario.write_text("initially\n  at(bot, p).\n", encoding="utf-8")
    manifest = compile_to(tmp_path / "out", domain, scenario)
    w = SimulatedWorld(manifest, WorldConfig(motion=MappingProxyType({"move": Motion(0.0, 1.0)})), 3)
    w.execute("move(bot,q)")
    assert w.trace[0].outcome == "slipped" and w.trace[0].effect == "move(bot,r)" and w.holds("at(bot,r)")


def test_the_locked_door_world_locks_d2_with_the_second_action(artifacts):
    w = SimulatedWorld.from_file(artifacts["return_dish"], WORLDS / "locked_door.toml", seed=0)
    for action in PLAN[:3]:
        w.execute(action)
    assert w.trace[1].events == ("lock(d2)",) and w.holds("locked(d2)")
    assert w.trace[2].outcome == "unchanged" and not w.holds("is_open(d2)")   # open has no effect
    w.execute("move(rob1,a3)")
    assert w.trace[3].outcome == "impossible" and w.holds("has_location(rob1,d2)")
    w.execute("ask_unlock(rob1,d2)")
    w.execute("open(rob1,d2)")
    assert w.holds("is_open(d2)")


def test_a_scheduled_event_not_executable_does_not_happen(artifacts):
    # p1 is at a2 already: move_person(p1,a2) cannot happen; moving to a1 can
    w = world(artifacts, exogenous=(Exogenous("move_person(p1,a2)", at=(0,)),
                                    Exogenous("move_person(p1,a1)", at=(1,))))
    w.execute("move(rob1,a2)")
    w.execute("move(rob1,d2)")
    assert w.trace[0].events == () and w.trace[1].events == ("move_person(p1,a1)",)
    assert w.holds("has_location(p1,a1)") and w.holds("has_location(rob1,d2)")


def test_a_person_moves_and_cannot_be_seated_where_they_were(artifacts):
    w = SimulatedWorld.from_file(artifacts["seat_guest"], WORLDS / "seat_moved.toml", seed=0)
    for action in ["move(rob1,a1)", "search_person(rob1,a1)", "seat_person(rob1,p1,t1)"]:
        w.execute(action)
    assert w.trace[0].events == ("move_person(p1,a3)",) and w.holds("has_location(p1,a3)")
    assert not w.holds("located(rob1,p1)") and w.trace[2].outcome == "impossible"


# --- sensing and the scene ---------------------------------------------------------------

def test_sensing_frequencies_match_the_configured_probabilities(artifacts):
    sensing = MappingProxyType({"has_location": Sensing(0.8, 0.1, 0.5)})
    w = world(artifacts, seed=11, sensing=sensing)
    hits = alarms = 0
    for _ in range(3000):
        seen = w.look(["has_location(rob1,a1)", "has_location(rob1,a2)"]).seen
        hits += seen["has_location(rob1,a1)"]
        alarms += seen["has_location(rob1,a2)"]
    assert abs(hits / 3000 - 0.8) < 0.025 and abs(alarms / 3000 - 0.1) < 0.02
    assert w.look(["has_location(rob1,a1)"]).seconds == 1.5      # 1 per look and 0.5 per atom


def test_by_default_sensing_is_the_manifests_calibration(artifacts):
    w = world(artifacts, seed=2)
    seen = sum(w.look(["is_open(d2)"]).seen["is_open(d2)"] for _ in range(2000))
    hits = sum(w.look(["has_wheels(t1,4)"]).seen["has_wheels(t1,4)"] for _ in range(2000))
    assert abs(seen / 2000 - 0.1) < 0.025 and abs(hits / 2000 - 0.9) < 0.025


def test_look_answers_for_defined_fluents_and_statics(artifacts):
    w = SimulatedWorld.from_file(artifacts["scene_delivery"], WORLDS / "scene.toml", seed=0)
    assert w.holds("has_wheels(ob1,4)") and w.holds("is_a(ob1,table)") and w.holds("has_size(ob1, medium)")
    assert set(w.look(["has_wheels(ob1,4)", "is_a(ob1,table)"]).seen) == {"has_wheels(ob1,4)", "is_a(ob1,table)"}


def test_the_scene_shows_size_and_colour_from_afar_and_wheels_only_near(artifacts):
    quiet = {"sensing": MappingProxyType({"default": Sensing(1.0, 0.0)})}
    config = SimulatedWorld.from_file(artifacts["scene_delivery"], WORLDS / "scene.toml").config
    import dataclasses
    w = SimulatedWorld(artifacts["scene_delivery"], dataclasses.replace(config, **quiet), 0)
    assert w.scene() == Looked({}, 0.0)                     # in the kitchen
    w.execute("move(rob1,d2)")
    w.execute("move(rob1,a2)")
    assert w.scene().seen == {"has_size(ob1,medium)": True, "has_color(ob1,white)": True}
    w.execute("move(rob1,a1)")
    assert w.scene().seen == {"has_size(ob1,medium)": True, "has_color(ob1,white)": True,
                              "has_wheels(ob1,4)": True, "has_location(ob1,dining)": True}


# --- seeds ----------------------------------------------------------------------------------

def _run(manifest: Path, world_file: Path, seed) -> list:
    w = SimulatedWorld.from_file(manifest, world_file, seed=seed)
    out = []
    for action in PLAN + PLAN:
        out.append(w.execute(action))
        out.append(w.look(["is_open(d2)", "has_location(rob1,a3)", "in_hand(rob1,ds1)"]))
        out.append(w.trace[-1])
    return out


def test_a_transition_from_facts_is_the_transition_from_externals(artifacts, monkeypatch):
    # Beyond EXTERNAL_LIMIT ground basic atoms each transition grounds a control of
    # its own from the state's facts: the same run, event for event, either way
    # (the locked door, the impossible move, the noise of one seed).
    from alc.runtime import world as world_module

    for name in ("locked_door.toml", "noisy_delivery.toml"):
        externals = _run(artifacts["return_dish"], WORLDS / name, 3)
        monkeypatch.setattr(world_module, "EXTERNAL_LIMIT", 0)
        facts = _run(artifacts["return_dish"], WORLDS / name, 3)
        monkeypatch.undo()
        assert facts == externals, name


def test_the_same_seed_replays_and_another_seed_differs(artifacts, tmp_path):
    noisy = WORLDS / "noisy_delivery.toml"
    first = _run(artifacts["return_dish"], noisy, 4)
    assert first == _run(artifacts["return_dish"], noisy, 4)
    assert first == _run(artifacts["return_dish"], noisy, np.random.SeedSequence(4))
    assert first != _run(artifacts["return_dish"], noisy, 5)
    script = ("import sys; from tests.test_world import _run; from pathlib import Path; "
              "print(repr(_run(Path(sys.argv[1]), Path(sys.argv[2]), 4)))")
    result = subprocess.run([sys.executable, "-c", script, str(artifacts["return_dish"]), str(noisy)],
                            capture_output=True, text=True, cwd=ROOT)
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == repr(first)


def test_looking_more_often_does_not_change_what_happens(artifacts):
    config = {"exogenous": (Exogenous("lock(d2)", rate=0.3),),
              "motion": MappingProxyType({"default": Motion(p_fail=0.3)})}
    traces = []
    for looks in (0, 3):
        w = world(artifacts, seed=9, **config)
        for action in PLAN * 3:
            w.execute(action)
            for _ in range(looks):
                w.look(["locked(d2)"])
        traces.append([(h.effect, h.outcome, h.events) for h in w.trace])
    assert traces[0] == traces[1]


# --- world files ------------------------------------------------------------------------------

@pytest.mark.parametrize("text, expected", [
    ('[initial]\ntrue = ["is_opn(d2)"]\n', [("R203", 2, 9)]),
    ('[sensing]\nis_open = { p_seen_if_true = 1.5 }\n', [("R207", 2, 30)]),
    ('[motion]\nmove = { p_fail = 0.1, p_slp = 0.2 }\n', [("R202", 2, 24)]),
    ('seed = 1\ncolour = "red"\n', [("R202", 2, 1)]),
    ('[initial]\nfalse = [\n  "is_open(d2)",\n  "locked(d2,a1)",\n]\n', [("R204", 4, 3)]),
    ('[[exogenous]]\naction = "lock(a2)"\nat = [1]\n', [("R206", 2, 10)]),
    ('[initial]\ntrue = ["has_location(rob1,a9)"]\n', [("R205", 2, 9)]),
    ('[durations]\nmove = -3\n', [("R208", 2, 8)]),
    ('[[exogenous]]\naction = "lock(d2)"\nat = [1, -2]\n', [("R208", 3, 10)]),
    ('[[scene]]\natoms = ["has_size(ob1,medium)"]\nwhen = ["-has_location(rob1,a1)"]\n', [("R205", 2, 10)]),
    ('[motion]\nmove = { p_fail = 0.7, p_slip = 0.5 }\n', [("R207", 2, 8)]),
    ('[initial]\ntrue = ["has_location(rob1,a2)"\n', [("R201", 2, 32)]),
    ('[initial]\ntrue = """x"""\n', [("R201", 2, 8)]),
    ('[motion.move]\np_fail = 0.1\n', [("R201", 1, 8)]),
    ('[[exogenous]]\naction = "lock(d2)"\n', [("R201", 1, 1)]),
    ('[initial]\ntrue = "locked(d2)"\n', [("R209", 2, 8)]),
    ('[sensing]\nis_opn = { p_seen_if_true = 0.5 }\n', [("R203", 2, 1)]),
    ('[motion]\nlock = { p_fail = 0.5 }\n', [("R203", 2, 1)]),
    ('[[exogenous]]\naction = "move(rob1,a2)"\nrate = 0.1\n', [("R203", 2, 10)]),
    ('[colour]\nred = 1\n', [("R202", 1, 1)]),
])
def test_every_world_file_error_is_located(artifacts, tmp_path, text, expected):
    assert error_at(artifacts, tmp_path, text) == expected


def test_the_scanner_locates_keys_values_inline_tables_and_arrays_of_tables():
    from alc.runtime.tomlspans import scan
    text = ('seed = 7   # a comment with "quotes" and = signs\n[motion]\nmove = { p_fail = 0.2, p_slip = 0.1 }\n'
            '[[exogenous]]\naction = "lock(d2)"\n[[exogenous]]\naction = \'lock(d2)\'\n'
            'at = [\n  1,  # one\n  "x,]y",\n]\n')
    spans = {path: (key.line, key.column, value.line, value.column, value.end_column)
             for path, (key, value) in scan(text, "w.toml").items()}
    assert spans[("seed",)] == (1, 1, 1, 8, 9)
    assert spans[("motion", "move", "p_slip")] == (3, 24, 3, 33, 36)
    assert spans[("motion", "move")][2:] == (3, 8, 38)
    assert spans[("exogenous", 0, "action")] == (5, 1, 5, 10, 20)
    assert spans[("exogenous", 1)][:2] == (6, 1)
    assert spans[("exogenous", 1, "at", 0)] == (9, 3, 9, 3, 4)
    assert spans[("exogenous", 1, "at", 1)] == (10, 3, 10, 3, 9)


def test_explain_finds_that_the_person_walked_away():
    from alc.explain import explain
    from alc.pipeline import compile_files

    result = explain(compile_files(RESTAURANT / "restaurant.al", RESTAURANT / "person_moved.al"))
    assert sorted(e.exogenous for e in result.explanations) == [
        (("move_person(p1,a1)", 0),), (("move_person(p1,a3)", 0),), (("move_person(p1,a4)", 0),)]


def test_an_initial_literal_the_domain_refuses_is_located(artifacts, tmp_path):
    # a door cannot be open and locked at once? It can: the domain allows it. A
    # table in the robot's hand cannot.
    text = '[initial]\ntrue = ["locked(d2)", "in_hand(rob1,t1)"]\n'
    assert error_at(artifacts, tmp_path, text) == [("R210", 2, 23)]


def test_an_initial_literal_overrides_the_scenarios_observation(artifacts, tmp_path):
    path = tmp_path / "w.toml"
    path.write_text('[initial]\ntrue = ["locked(d2)"]\n', encoding="utf-8")
    assert SimulatedWorld.from_file(artifacts["return_dish"], path).holds("locked(d2)")


def test_a_world_file_diagnostic_renders_with_its_source(artifacts, tmp_path):
    from alc.diagnostics import render_all
    path = tmp_path / "w.toml"
    path.write_text('[initial]\ntrue = ["is_opn(d2)"]\n', encoding="utf-8")
    with pytest.raises(WorldError) as caught:
        SimulatedWorld.from_file(artifacts["return_dish"], path)
    text = render_all(caught.value.diagnostics, caught.value.sources)
    assert text.startswith("w.toml:2:9: R203") and "did you mean `is_open`?" in text


def test_the_docs_world_file_is_valid(artifacts, tmp_path):
    text = (ROOT / "docs" / "runtime.md").read_text(encoding="utf-8")
    [block] = re.findall(r"^```toml\n(.*?)^```$", text, flags=re.M | re.S)
    path = tmp_path / "doc.toml"
    path.write_text(block, encoding="utf-8")
    w = SimulatedWorld.from_file(artifacts[re.search(r"Goes with (\w+)\.al", block).group(1)], path)
    assert w.holds("locked(d2)") and w.config.seed == 7 and w.config.exogenous[0].at == (1,)


def test_every_shipped_world_loads_against_its_scenario(artifacts):
    shipped = sorted(WORLDS.glob("*.toml"))
    assert {p.stem for p in shipped} == {"locked_door", "scene", "noisy_delivery", "seat_moved"}
    for path in shipped:
        scenario = re.search(r"^# Goes with (\w+)\.al", path.read_text(encoding="utf-8")).group(1)
        w = SimulatedWorld.from_file(artifacts[scenario], path, seed=0)
        w.execute(PLAN[0] if scenario == "return_dish" else "move(rob1,a1)")
        assert w.step == 1, path.name


def test_a_world_pickles_without_its_clingo_control(artifacts):
    import pickle
    w = world(artifacts)
    w.execute("move(rob1,a2)")
    again = pickle.loads(pickle.dumps(w))
    again.execute("move(rob1,d2)")
    w.execute("move(rob1,d2)")
    assert again.state == w.state and again.holds("has_location(rob1,d2)")


def test_the_docs_table_lists_every_world_file_code():
    from alc.diagnostics import CODES

    text = (ROOT / "docs" / "runtime.md").read_text(encoding="utf-8")
    rows = re.findall(r"^\| (R2\d\d) \| ([a-z0-9-]+) \|", text, re.M)
    assert rows == sorted((code, rule.name) for code, rule in CODES.items() if code.startswith("R2"))
