"""Relevance: the lifted relevant fluents of each action, and REBA's relevant
object constants of each transition of a plan, read off the ``relevance(t)`` part.

The expected ground sets are worked out by hand from REBA's definition for the
plan of return_dish.al (Example 1), from s1 = {rob1 at a1 (in dining, on f1),
holding ds1 (so ds1 at a1 too), d2 closed and unlocked, t1 at a1, t2 at a4, c1
and p1 at a2}:

step 0, move(rob1, a2):
  (1) the action: rob1, a2.
  (2) what changes: has_location(rob1 / ds1, a1) true -> false and
      has_location(rob1 / ds1, a2) false -> true (ds1 is carried); can_move(rob1, a2)
      true -> false, can_move(rob1, a1) and can_move(rob1, d2) false -> true (a2's
      neighbours). The room and floor stay the same. Adds a1, ds1, d2.
  (3) executability conditions of move, literals that hold in s1: has_location(rob1,
      a2) does not hold, nor -can_move(rob1, a2); in `has_location(R, D), -is_open(D),
      L != D` (D a door), has_location(rob1, d2) does not hold, so -is_open(d2) is
      not anchored. Adds nothing.
  = {rob1, a1, a2, d2, ds1}: not t1 (at a1 too), c1 or p1 (at a2), t2, a3, a4.
step 2, open(rob1, d2): (1) rob1, d2; (2) is_open(d2); (3) -has_location(rob1, d2)
  does not hold (the robot is at d2), nor is_open(d2). = {rob1, d2}.
step 4, putdown(rob1, ds1): (1) rob1, ds1; (2) in_hand(rob1, ds1) only (ds1 stays
  at a3 by inertia). = {rob1, ds1}.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

import clingo
import pytest

from alc.errors import NoAnswerSet
from alc.pipeline import compile_files
from alc.relevance import PART, ground_relevance, lifted_relevance, lower_relevance
from alc.solve import Mode, Session, Step, plan

ROOT = Path(__file__).resolve().parent.parent
RESTAURANT = ROOT / "domains" / "restaurant" / "restaurant.al"
RETURN_DISH = ROOT / "domains" / "restaurant" / "return_dish.al"
PLAN = [Step(0, ("move(rob1,a2)",)), Step(1, ("move(rob1,d2)",)), Step(2, ("open(rob1,d2)",)),
        Step(3, ("move(rob1,a3)",)), Step(4, ("putdown(rob1,ds1)",))]


@pytest.fixture(scope="module")
def compiled():
    return compile_files(RESTAURANT, RETURN_DISH)


@pytest.fixture(scope="module")
def transitions(compiled):
    return ground_relevance(compiled, PLAN)


def scaled_restaurant(n: int):
    """bench/bench_belief.py's generator: the restaurant with n areas."""
    spec = importlib.util.spec_from_file_location("bench_belief", ROOT / "bench" / "bench_belief.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.restaurant(n)


def write(tmp_path: Path, name: str, text: str) -> Path:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


# --- lifted ------------------------------------------------------------------------

def test_lifted_relevance_of_move(compiled):
    move = lifted_relevance(compiled.model)["move"]
    assert move.changed == ("has_location",)
    assert move.conditions == ("can_move", "has_location", "is_open")
    # in_hand by `has_location(O, L) if has_location(R, L), in_hand(R, O)`, whose head
    # is relevant; locked and located are connected to has_location by no constraint.
    assert {"can_move", "has_location", "in_hand", "is_open"} <= set(move.fluents)
    assert not {"locked", "located"} & set(move.fluents)
    assert {"robot", "location", "thing", "object", "door"} <= set(move.sorts)


def test_lifted_closure_follows_constraints_both_ways(tmp_path):
    domain = write(tmp_path, "d.al", """
sorts s.
objects x : s.
fluents
  basic f(s). basic g(s). basic h(s). basic k(s). basic m(s).
actions agent a(s). agent b(s).
laws
  a(X) causes f(X) if -m(X).
  g(X) if f(X).           % head of a constraint whose body is relevant
  f(X) if h(X).           % body of a constraint whose head is relevant
  k(X) if -k(X), m(X).    % m is relevant to a, so k is too
  b(X) causes m(X).
""")
    relevance = lifted_relevance(compile_files(domain).model)
    assert relevance["a"].changed == ("f",)
    assert relevance["a"].conditions == ("m",)
    assert relevance["a"].fluents == ("f", "g", "h", "k", "m")
    assert relevance["b"].fluents == ("k", "m")
    assert relevance["b"].sorts == ("s",)


def _closed_by_rounds(start, model):
    """The closure as its definition reads: add a constraint's fluents while its
    head or a body fluent is relevant, until nothing changes."""
    fluents = {p.name for p in model.signature.fluents()}
    relevant, grown = set(start), True
    while grown:
        grown = False
        for checked in model.constraints:
            names = {checked.node.head.atom.name} | {c.atom.name for c in checked.node.body
                                                     if hasattr(c, "atom") and c.atom.name in fluents}
            if names & relevant and not names <= relevant:
                relevant |= names
                grown = True
    return relevant


@pytest.mark.parametrize("name", ["restaurant", "blocks", "circuit", "tweety", "generated"])
def test_lifted_relevance_is_the_closure_by_rounds(name, tmp_path):
    from bench.gen import domain as generated
    if name == "generated":
        path = tmp_path / "generated.al"
        path.write_text(generated(600), encoding="utf-8")
    else:
        (path,) = (ROOT / "domains").glob(f"*/{name}.al")
    model = compile_files(path).model
    for action, relevance in lifted_relevance(model).items():
        start = set(relevance.changed) | set(relevance.conditions)
        assert set(relevance.fluents) == _closed_by_rounds(start, model), action


# --- ground: the rules --------------------------------------------------------------

def test_relevance_part_is_separate_and_after_the_planning_parts(compiled):
    text = compiled.domain.text
    assert text.count(f"#program {PART}(alc_t).") == 1
    assert text.index(f"#program {PART}(alc_t).") > text.index("#program check(alc_t).")
    relevance = text[text.index(f"#program {PART}(alc_t)."):]
    assert "alc_relevant_object" in relevance and "alc_relevant_fluent" in relevance
    assert "alc_relevant" not in text[:text.index(f"#program {PART}(alc_t).")]
    assert any(p["name"] == PART for p in compiled.manifest()["program"]["parts"])


def test_executability_rules_carry_their_origin_and_anchor_negative_literals(compiled):
    rules = lower_relevance(compiled.model)
    door = next(b for b in rules.conditions if "-is_open(D)" in b.source)
    assert door.span.line > 0
    negated = [r for r in door.rules if r.startswith("alc_condition(is_open(D)")]
    assert len(negated) == 1
    assert "not holds(is_open(D), alc_t-1)" in negated[0]
    assert "holds(has_location(R, D), alc_t-1)" in negated[0] and "door(D)" in negated[0]


def test_planner_does_not_ground_the_relevance_part(compiled):
    agents = compiled.model.signature.agent_actions()
    result = plan(compiled.programs(), 0, agents, 8, mode=Mode(restoring=True))
    assert result.status == "found" and result.plans[0] == tuple(PLAN)
    session = Session(compiled.programs(), Mode(restoring=True))
    session.grow(2)
    models = session.models()
    assert models and not any(s.name.startswith("alc_relevant") for s in models[0])


def test_clingo_grounds_the_relevance_part_without_errors(compiled):
    messages = []
    control = clingo.Control(["--models=1"], logger=lambda code, text: messages.append((code, text)),
                             message_limit=100)
    for text in compiled.programs():
        control.add("base", [], text)
    control.ground([("base", [])] + [(part, [clingo.Number(t)]) for t in range(3)
                                     for part in ("step", "history", "cardinality", "interface") + ("initial",) * (t == 0)])
    control.ground([(PART, [clingo.Number(t)]) for t in (1, 2)])
    assert not [t for c, t in messages if c == clingo.MessageCode.RuntimeError]
    assert control.solve().satisfiable


# --- ground: REBA's sets on Example 1 -----------------------------------------------

def test_move_from_a1_to_a2(transitions):
    first = transitions[0]
    assert first.actions == ("move(rob1,a2)",)
    assert set(first.objects) == {"rob1", "a1", "a2", "d2", "ds1"}
    assert not {"t1", "t2", "c1", "p1", "a3", "a4", "dining", "kitchen", "f1"} & set(first.objects)
    assert {"has_location(rob1,a1)", "has_location(rob1,a2)", "has_location(ds1,a2)",
            "can_move(rob1,d2)"} <= set(first.changed)
    assert not any("dining" in atom for atom in first.changed)


def test_relevant_fluents_are_those_over_relevant_objects(transitions):
    fluents = set(transitions[0].fluents)
    assert {"has_location(rob1,a2)", "has_location(ds1,d2)", "in_hand(rob1,ds1)", "is_open(d2)",
            "locked(d2)", "can_move(rob1,d2)"} <= fluents
    assert not any(atom.startswith(("has_location(t1", "has_location(p1", "located(")) for atom in fluents)
    assert "in_hand(rob1,rob1)" not in fluents      # only well-sorted atoms


def test_open_and_putdown(transitions):
    assert set(transitions[2].objects) == {"rob1", "d2"}
    assert transitions[2].changed == ("is_open(d2)",)
    assert set(transitions[4].objects) == {"rob1", "ds1"}
    assert transitions[4].changed == ("in_hand(rob1,ds1)",)


def test_move_through_the_door_changes_rooms(transitions):
    # From a2 to d2 the robot leaves the dining room: has_location(rob1, dining) changes.
    assert {"rob1", "a1", "a2", "a3", "d2", "dining", "ds1"} == set(transitions[1].objects)


def test_a_plan_result_or_steps_give_the_same(compiled, transitions):
    agents = compiled.model.signature.agent_actions()
    result = plan(compiled.programs(), 0, agents, 8, mode=Mode(restoring=True))
    assert ground_relevance(compiled, result) == transitions


def test_a_plan_that_cannot_run_is_an_error(compiled):
    with pytest.raises(NoAnswerSet):
        ground_relevance(compiled, [Step(0, ("move(rob1,a4)",))])


def test_closed_doors_elsewhere_are_not_relevant(tmp_path):
    """REBA's rule 3 read literally would count every closed door through
    `-is_open(D)`; anchored, only the door the robot stands at could count."""
    domain_text, scenario_text, _ = scaled_restaurant(10)
    compiled = compile_files(write(tmp_path, "r10.al", domain_text), write(tmp_path, "s10.al", scenario_text))
    [first] = ground_relevance(compiled, [Step(0, ("move(rob1,a2)",))])
    assert set(first.objects) == {"rob1", "a1", "a2", "d2", "ds1"}
