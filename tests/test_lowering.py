"""Lowering choices that must not change the answer sets."""

from pathlib import Path

import clingo
import pytest

from alc.emit import render_domain, render_scenario
from alc.lower import lower_domain, lower_scenario
from alc.pipeline import compile_files
from alc.relevance import lower_relevance

from bench.gen import domain as generated_domain
from helpers import SHIPPED, literals_naming_a_fluent

ROOT = Path(__file__).resolve().parent.parent
BLOCKS = ROOT / "domains" / "blocks"
RESTAURANT = ROOT / "domains" / "restaurant"


def answer_sets(programs, steps, parts=("step",)):
    """Every (optimal) answer set of the history, as frozensets of holds/occurs atoms."""
    control = clingo.Control(["--models=0", "--warn=none", "--opt-mode=optN"])
    for text in programs:
        control.add("base", [], text)
    control.ground([("base", [])])
    for t in range(steps + 1):
        control.ground([(part, [clingo.Number(t)]) for part in parts])
    found = set()

    def on_model(model):  # returning False would stop the search
        if model.optimality_proven or not model.cost:
            found.add(frozenset(str(a) for a in model.symbols(atoms=True) if a.name in ("holds", "occurs")))

    control.solve(on_model=on_model)
    return found


def both_encodings(domain, scenario):
    compiled = compile_files(domain, scenario)
    textbook = render_domain(compiled.model, lower_domain(compiled.model, linear_uniqueness=False))
    return [compiled.domain.text, compiled.scenario.text], [textbook.text, compiled.scenario.text]


def open_instance(instance: str, folder: Path) -> Path:
    """A blocks instance with its initial state left partly open (the blocks on the
    table unsaid), so that awareness and uniqueness have work to do, and its top
    block put on the table."""
    source = (BLOCKS / f"{instance}.al").read_text(encoding="utf-8")
    source = source[:source.index("\ngoal")]
    lines = [l for l in source.splitlines() if not l.strip().startswith("on(") or "tab)" not in l]
    top = {"tower3": "b1", "sussman": "c"}[instance]
    scenario = folder / f"{instance}.al"
    scenario.write_text("\n".join(lines) + f"\nhistory\n  hpd(put({top}, tab), 0).\n", encoding="utf-8")
    return scenario


@pytest.mark.parametrize("instance", ["tower3", "sussman"])
def test_linear_uniqueness_keeps_the_answer_sets_of_the_blocks_world(instance, tmp_path):
    linear, textbook = both_encodings(BLOCKS / "blocks.al", open_instance(instance, tmp_path))
    expected = answer_sets(textbook, 1)
    assert expected  # the comparison says something only if there are answer sets
    assert answer_sets(linear, 1) == expected


def test_linear_uniqueness_keeps_the_answer_sets_of_the_restaurant():
    linear, textbook = both_encodings(RESTAURANT / "restaurant.al", RESTAURANT / "locked_door.al")
    parts = ("step", "diagnose", "cardinality")
    expected = answer_sets(textbook, 3, parts)
    assert len(expected) > 1
    assert answer_sets(linear, 3, parts) == expected


# --- a predicate per fluent and action (alc.lower.Vocabulary) -----------------------

# The parts grounded at each step: the history with planning one action at a time,
# any set of actions at once, minimal explanations, every explanation.
MODES = [("step", "sequential", "cardinality"), ("step", "concurrent", "cardinality"),
         ("step", "diagnose", "cardinality"), ("step", "diagnose_all", "cardinality")]
# More optimal answer sets than this (an initial state left open: millions of
# states) are compared by their brave and cautious consequences instead.
LIMIT = 5_000


def both_vocabularies(domain, scenario):
    """The compiled programs, and the same lowered over holds/2 and occurs/2 as
    before there was a predicate per fluent and action; and the current step."""
    compiled = compile_files(domain, scenario)
    model = compiled.model
    reference = lower_domain(model, indexed=False)
    old = [render_domain(model, reference, lower_relevance(model)).text]
    if scenario is not None:
        old.append(render_scenario(model, lower_scenario(model, indexed=False)).text)
    now = compiled.lowered_scenario.current_step if compiled.lowered_scenario else 0
    return compiled.programs(), old, now


def grounded(programs, steps, parts, enum_mode="auto", at_once=True) -> clingo.Control:
    """The programs with base and the parts at steps 0..steps grounded in one call,
    as alc.solve.Session grows a history, or one call a step (``at_once`` False),
    as runtime.transition does."""
    control = clingo.Control(["--models=0", "--warn=none", "--opt-mode=optN", f"--enum-mode={enum_mode}"])
    for text in programs:
        control.add("base", [], text)
    control.ground([("base", [])])
    calls = [[(part, [clingo.Number(t)]) for part in parts] for t in range(steps + 1)]
    for call in ([sum(calls, [])] if at_once else calls):
        control.ground(call)
    return control


def optimal(control: clingo.Control, limit: int | None = None) -> list[frozenset[str]]:
    """The optimal answer sets (with enum_mode brave or cautious, the last is the
    consequences), as frozensets of holds, -holds, occurs and -occurs atoms; with
    ``limit``, only whether there are more than that many (a list of empty sets)."""
    found = []

    def on_model(model):
        if model.optimality_proven or not model.cost:
            found.append(frozenset() if limit else
                         frozenset(str(a) for a in model.symbols(atoms=True) if a.name in ("holds", "occurs")))
        return not limit or len(found) <= limit

    control.solve(on_model=on_model)
    return found


def pair_id(pair) -> str:
    domain, scenario = pair
    return f"{domain.stem}+{scenario.stem}" if scenario else domain.stem


def assert_same_answer_sets(indexed, reference, steps):
    """The same answer sets, in every mode; grounded step by step too. (The
    reference grounded step by step is not a reference: clingo 5.8 then admits,
    on restaurant+fetch_dish, a model with both holds(in_hand(rob1,t1),1) and its
    complement.)"""
    for parts in MODES:
        if len(optimal(grounded(reference, steps, parts), LIMIT)) <= LIMIT:
            expected = set(optimal(grounded(reference, steps, parts)))
            assert set(optimal(grounded(indexed, steps, parts))) == expected, parts
            assert set(optimal(grounded(indexed, steps, parts, at_once=False))) == expected, parts
            continue
        for enum_mode in ("brave", "cautious"):
            consequences = [optimal(grounded(programs, steps, parts, enum_mode))[-1]
                            for programs in (indexed, reference)]
            assert consequences[0] == consequences[1], (parts, enum_mode)


@pytest.mark.parametrize("pair", SHIPPED, ids=pair_id)
def test_a_predicate_per_fluent_and_action_keeps_the_answer_sets(pair):
    # The history and one step beyond it, in every mode the solver grounds.
    indexed, reference, now = both_vocabularies(*pair)
    assert_same_answer_sets(indexed, reference, now + 1)


@pytest.mark.parametrize("instance", ["tower3", "sussman"])
def test_a_predicate_per_fluent_and_action_keeps_an_open_initial_state(instance, tmp_path):
    indexed, reference, now = both_vocabularies(BLOCKS / "blocks.al", open_instance(instance, tmp_path))
    assert_same_answer_sets(indexed, reference, 2)


def test_no_rule_names_a_fluent_or_action_inside_the_interface(tmp_path):
    # What keeps grounding linear in the number of laws: the laws and the axioms
    # per fluent and action read their own predicates, never holds(f(..), t).
    generated = tmp_path / "generated.al"
    generated.write_text(generated_domain(100), encoding="utf-8")
    for domain, scenario in SHIPPED + [(generated, None)]:
        indexed, reference, _ = both_vocabularies(domain, scenario)
        assert literals_naming_a_fluent("\n".join(indexed)) == [], pair_id((domain, scenario))
    assert literals_naming_a_fluent("\n".join(reference))  # the check finds them where they are
