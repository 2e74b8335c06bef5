"""Reasoning with histories: explanations, defaults, CR rules and queries, on the
paper's examples and the textbook's classics."""

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from alc.cli import app
from alc.explain import explain, query
from alc.parse import parse_literal
from alc.diagnostics import Diagnostics
from alc.pipeline import compile_files
from alc.solve import SUBSET

ROOT = Path(__file__).resolve().parent.parent
RESTAURANT = ROOT / "domains" / "restaurant"
TEXTBOOK = ROOT / "domains" / "textbook"
runner = CliRunner()


def restaurant(scenario: str):
    return compile_files(RESTAURANT / "restaurant.al", RESTAURANT / f"{scenario}.al")


def exogenous(result):
    return [e.exogenous for e in result.explanations]


def run(*args):
    result = runner.invoke(app, [str(a) for a in args])
    assert result.exception is None or isinstance(result.exception, SystemExit), result.exception
    return result


# --- Example 1: the locked door ---------------------------------------------------

def test_every_minimal_explanation_of_the_locked_door_is_one_lock_before_the_observation():
    result = explain(restaurant("locked_door"))
    assert result.status == "explained"
    assert exogenous(result) == [(("lock(d2)", 0),), (("lock(d2)", 1),)]
    for explanation in result.explanations:
        assert not explanation.assumptions
        (action, step), = explanation.exogenous
        assert action == "lock(d2)" and step < 3


def test_every_explanation_lists_the_non_minimal_ones_too():
    minimal = set(exogenous(explain(restaurant("locked_door"))))
    every = set(exogenous(explain(restaurant("locked_door"), every=True)))
    assert minimal < every
    assert all(any(set(m) <= set(e) for m in minimal) for e in every)
    assert (("lock(d2)", 0), ("lock(d2)", 1)) in every


def test_after_explaining_the_robot_asks_for_the_door_to_be_unlocked_and_finishes():
    result = run("plan", RESTAURANT / "restaurant.al", RESTAURANT / "locked_door.al", "--format", "json")
    assert result.exit_code == 0
    data = json.loads(result.stdout)
    assert data["start_step"] == 3
    assert [a for s in data["plan"] for a in s["actions"]] == [
        "ask_unlock(rob1,d2)", "open(rob1,d2)", "move(rob1,a3)", "putdown(rob1,ds1)"]
    assert data["explained_by"] and all(e.startswith("expl(lock(d2),") for e in data["explained_by"])


def test_explain_text_and_json():
    text = run("explain", RESTAURANT / "restaurant.al", RESTAURANT / "locked_door.al")
    assert text.exit_code == 0
    assert "lock(d2) happened at step 0" in text.stdout and "lock(d2) happened at step 1" in text.stdout
    data = json.loads(run("explain", RESTAURANT / "restaurant.al", RESTAURANT / "locked_door.al",
                          "--all", "--format", "json").stdout)
    assert data["mode"] == "all" and data["status"] == "explained"
    assert len(data["explanations"]) > 2


def test_a_consistent_history_needs_no_explanation():
    result = explain(restaurant("return_dish"))
    assert result.status == "consistent"
    assert all(e.empty for e in result.explanations)


# --- Example 2: partial scene descriptions ---------------------------------------

def assumed(result):
    return sorted(tuple(lit for _, lit in e.assumptions) for e in result.explanations)


def test_a_white_medium_object_seen_from_afar_is_a_table_or_a_chair():
    result = explain(restaurant("scene_far"))
    assert result.status == "explained"
    assert assumed(result) == [("is_a(ob1,chair)",), ("is_a(ob1,table)",)]


def test_seen_closer_with_wheels_in_the_dining_room_it_is_a_table():
    assert assumed(explain(restaurant("scene_near"))) == [("is_a(ob1,table)",)]


# --- defaults ---------------------------------------------------------------------

def test_a_dish_is_by_default_on_the_table_at_a2():
    compiled = restaurant("fetch_dish")
    answer = query(compiled, _literal("has_location(ds2, a2)"), 0)
    assert answer.answer == "true"
    result = run("plan", RESTAURANT / "restaurant.al", RESTAURANT / "fetch_dish.al", "--format", "json")
    data = json.loads(result.stdout)
    assert [a for s in data["plan"] for a in s["actions"]] == [
        "move(rob1,a2)", "pickup(rob1,ds2)", "move(rob1,a1)", "putdown(rob1,ds2)"]


def test_when_it_is_not_there_the_weaker_default_puts_it_in_the_kitchen():
    compiled = restaurant("dish_not_at_table")
    assert query(compiled, _literal("has_location(ds2, a2)"), 0).answer == "false"
    assert query(compiled, _literal("has_location(ds2, kitchen)"), 0).answer == "true"
    defaults = {d for e in explain(compiled).explanations for d in e.defaults}
    assert ("dish_at_table", "-has_location(ds2,a2)") in defaults
    data = json.loads(run("plan", RESTAURANT / "restaurant.al", RESTAURANT / "dish_not_at_table.al",
                          "--format", "json").stdout)
    assert data["status"] == "found" and data["start_step"] == 1
    assert "open(rob1,d2)" in [a for s in data["plan"] for a in s["actions"]]


def test_a_plan_cannot_explain_the_history_away():
    # Without settling the history first, the goal at horizon 0 was "reached" by
    # assuming the dish was already at a1, defeating its default.
    data = json.loads(run("plan", RESTAURANT / "restaurant.al", RESTAURANT / "fetch_dish.al",
                          "--format", "json").stdout)
    assert data["length"] == 4


def _literal(text):
    return parse_literal(text, "<test>", Diagnostics())


def tweety(literal):
    compiled = compile_files(TEXTBOOK / "tweety.al", TEXTBOOK / "empty.al")
    return query(compiled, _literal(literal), None).answer


def test_tweety():
    assert tweety("flies(sam)") == "true"
    assert tweety("flies(tweety)") == "false"
    assert tweety("flies(pat)") == "unknown"
    assert tweety("-flies(pat)") == "unknown"


# --- diagnosis: minimal versus every explanation ------------------------------------

def test_circuit_minimal_and_every_explanation_differ_in_number():
    compiled = compile_files(TEXTBOOK / "circuit.al", TEXTBOOK / "dark_bulb.al")
    minimal = explain(compiled)
    every = explain(compiled, every=True)
    assert exogenous(minimal) == [(("break(b1)", 0),), (("power_failure", 0),)]
    assert len(exogenous(every)) == 3
    assert (("break(b1)", 0), ("power_failure", 0)) in exogenous(every)


# --- CR semantics -------------------------------------------------------------------

def test_cardinality_and_subset_minimal_cr_semantics_differ():
    compiled = compile_files(TEXTBOOK / "choices.al", TEXTBOOK / "empty.al")
    assert assumed(explain(compiled)) == [("a",)]
    assert assumed(explain(compiled, semantics=SUBSET)) == [("a",), ("b", "c")]
    text = run("explain", TEXTBOOK / "choices.al", TEXTBOOK / "empty.al", "--cr-semantics", "subset")
    assert text.exit_code == 0 and "b (by r2); c (by r3)" in text.stdout


def test_subset_semantics_lists_every_answer_set_of_a_minimal_set_of_applications():
    # In locked_door both defaults on the dish fail in every explanation: one set
    # of CR rule applications for all six sets of locks, which clingo's domRec
    # enumeration alone would list once (with any moves of p1 beside them, which
    # the history neither needs nor rules out). A query sees both values of a
    # fluent that the scene leaves open, under either semantics.
    compiled = restaurant("locked_door")
    every = {e.exogenous for e in explain(compiled, every=True).explanations}
    assert len({tuple(x for x in locks if x[0].startswith("lock(")) for locks in every}) == 6
    assert {e.exogenous for e in explain(compiled, every=True, semantics=SUBSET).explanations} == every
    for semantics in ("cardinality", "subset"):
        result = run("query", RESTAURANT / "restaurant.al", RESTAURANT / "scene_far.al", "in_hand(rob1, ds1)",
                     "--at", 0, "--cr-semantics", semantics, "--format", "json")
        assert result.exit_code == 0 and json.loads(result.stdout)["answer"] == "unknown", semantics


def test_the_fewest_records_in_conflict_under_either_cr_semantics(tmp_path):
    # -a alone conflicts with the constraints (a CR rule would restore a, b or c,
    # but the records say otherwise): dropping it lets r1 apply. Under the subset
    # semantics the relaxation is optimised too.
    domain = tmp_path / "cr.al"
    domain.write_text("fluents\n  basic a.\n  basic b.\n  basic c.\nactions\n  agent look.\n"
                      "laws\n  look causes a.\n  r1: initially a :+ .\n  r2: initially b :+ .\n"
                      "  r3: initially c :+ .\n  false if -a, -b.\n  false if -a, -c.\n", encoding="utf-8")
    scenario = tmp_path / "s.al"
    scenario.write_text("initially\n  -a. -b. -c.\n", encoding="utf-8")
    for semantics in ("cardinality", "subset"):
        result = run("explain", domain, scenario, "--cr-semantics", semantics)
        assert result.exit_code == 1 and result.stderr.count("P102") == 1, (semantics, result.stderr)


def test_answer_sets_differing_only_in_applicability_are_shown_once():
    # scene_far has many answer sets (the awareness axiom picks ob1's unknown
    # location) but two interpretations.
    assert len(explain(restaurant("scene_far")).explanations) == 2


# --- queries --------------------------------------------------------------------------

@pytest.mark.parametrize("literal, at, answer", [
    ("is_open(d2)", 3, "false"),
    ("locked(d2)", 3, "true"),
    ("locked(d2)", 1, "unknown"),      # locked at step 0 or at step 1
    ("locked(d2)", 0, "false"),        # observed unlocked initially
    ("has_location(rob1, d2)", 3, "true"),
])
def test_query_across_answer_sets(literal, at, answer):
    result = run("query", RESTAURANT / "restaurant.al", RESTAURANT / "locked_door.al", literal,
                 "--at", at, "--format", "json")
    assert result.exit_code == 0, result.stderr
    data = json.loads(result.stdout)
    assert data["answer"] == answer
    assert data["explained_history"] is True


def test_query_a_negated_literal_after_double_dash():
    result = run("query", TEXTBOOK / "tweety.al", TEXTBOOK / "empty.al", "--", "-flies(tweety)")
    assert result.exit_code == 0 and "true" in result.stdout


def test_query_errors_are_located():
    bad = run("query", RESTAURANT / "restaurant.al", RESTAURANT / "locked_door.al", "is_opn(d2)")
    assert bad.exit_code == 1 and "C104" in bad.stderr and "did you mean `is_open`" in bad.stderr
    beyond = run("query", RESTAURANT / "restaurant.al", RESTAURANT / "locked_door.al", "is_open(d2)",
                 "--at", 1001)
    assert beyond.exit_code == 2 and "1000" in beyond.output     # past the 1,000 steps a history may run to
    static = run("query", TEXTBOOK / "tweety.al", TEXTBOOK / "empty.al", "flies(sam)", "--at", 0)
    assert static.exit_code == 1 and "<query>:1:1: H105" in static.stderr
    broken = run("query", RESTAURANT / "restaurant.al", RESTAURANT / "locked_door.al", "is_open(d2")
    assert broken.exit_code == 1 and "<query>:1:" in broken.stderr


# --- histories no explanation can mend --------------------------------------------------

def test_an_unexplainable_history_names_the_observation_in_conflict(tmp_path):
    scenario = tmp_path / "teleport.al"
    scenario.write_text(
        "initially\n  has_location(rob1, a1).\n  in_hand(rob1, ds1).\n  -is_open(d2).\n"
        "history\n  hpd(move(rob1, a2), 0).\n  obs(has_location(rob1, a4), true, 1).\n",
        encoding="utf-8")
    for command in ("explain", "plan"):
        if command == "plan":
            scenario.write_text(scenario.read_text() + "goal\n  has_location(ds1, a3).\n")
        result = run(command, RESTAURANT / "restaurant.al", scenario)
        assert result.exit_code == 1
        assert f"{scenario}:7:3: P102" in result.stderr
        assert "Traceback" not in result.stderr


def test_an_observation_of_an_undeclared_fluent_is_a_diagnostic(tmp_path):
    scenario = tmp_path / "typo.al"
    scenario.write_text("history\n  obs(is_opn(d2), false, 1).\n", encoding="utf-8")
    result = run("explain", RESTAURANT / "restaurant.al", scenario)
    assert result.exit_code == 1 and f"{scenario}:2:7: C103" in result.stderr


# --- seating a person at a table -------------------------------------------------------

@pytest.mark.parametrize("scenario, expected", [
    ("seat_guest", ["move(rob1,a1)", "search_person(rob1,a1)", "seat_person(rob1,p1,t1)"]),
    ("seat_guest_kitchen", ["move(rob1,a2)", "move(rob1,d2)", "open(rob1,d2)", "move(rob1,a3)",
                            "search_person(rob1,a3)", "seat_person(rob1,p1,t1)"]),
])
def test_seating_a_guest(scenario, expected):
    result = run("plan", RESTAURANT / "restaurant.al", RESTAURANT / f"{scenario}.al", "--all",
                 "--format", "json")
    data = json.loads(result.stdout)
    assert [[a for s in plan for a in s["actions"]] for plan in data["plans"]] == [expected]
