"""Lowering choices that must not change the answer sets."""

from pathlib import Path

import clingo
import pytest

from alc.emit import render_domain
from alc.lower import lower_domain
from alc.pipeline import compile_files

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


@pytest.mark.parametrize("instance", ["tower3", "sussman"])
def test_linear_uniqueness_keeps_the_answer_sets_of_the_blocks_world(instance, tmp_path):
    # Leave the initial state partly open so that uniqueness has work to do.
    source = (BLOCKS / f"{instance}.al").read_text(encoding="utf-8")
    source = source[:source.index("\ngoal")]
    lines = [l for l in source.splitlines() if not l.strip().startswith("on(") or "tab)" not in l]
    top = {"tower3": "b1", "sussman": "c"}[instance]
    scenario = tmp_path / f"{instance}.al"
    scenario.write_text("\n".join(lines) + f"\nhistory\n  hpd(put({top}, tab), 0).\n", encoding="utf-8")
    linear, textbook = both_encodings(BLOCKS / "blocks.al", scenario)
    expected = answer_sets(textbook, 1)
    assert expected  # the comparison says something only if there are answer sets
    assert answer_sets(linear, 1) == expected


def test_linear_uniqueness_keeps_the_answer_sets_of_the_restaurant():
    linear, textbook = both_encodings(RESTAURANT / "restaurant.al", RESTAURANT / "locked_door.al")
    parts = ("step", "diagnose", "cardinality")
    expected = answer_sets(textbook, 3, parts)
    assert len(expected) > 1
    assert answer_sets(linear, 3, parts) == expected


def test_a_variable_named_only_by_a_negated_defined_fluent_gets_a_sort_guard(tmp_path):
    # `-d(X)` is lowered as `not holds(d(X), t)`, which binds nothing: without a
    # guard clingo refuses the rule as unsafe.
    domain = tmp_path / "d.al"
    domain.write_text(
        "sorts\n  thing.\nobjects\n  a, b : thing.\n"
        "fluents\n  basic f(thing).\n  basic g(thing).\n  defined d(thing).\n"
        "actions\n  agent act(thing).\n"
        "laws\n  act(X) causes g(X).\n  d(X) if g(X).\n  f(X) if -d(X).\n"
        "  act(X) causes -f(Y) if -d(Y).\n  impossible act(X) if -d(Y), -f(Y).\n", encoding="utf-8")
    scenario = tmp_path / "s.al"
    scenario.write_text("initially\n  -g(a). g(b). -f(b).\nhistory\n  hpd(act(a), 0).\n", encoding="utf-8")
    compiled = compile_files(domain, scenario)
    assert "holds(f(X), t) :- not holds(d(X), t), thing(X)." in compiled.domain.text
    found = {frozenset(a for a in answer if not a.startswith("-"))
             for answer in answer_sets([compiled.domain.text, compiled.scenario.text], 1)}
    assert found == {frozenset({"holds(g(b),0)", "holds(d(b),0)", "holds(f(a),0)",
                                "occurs(act(a),0)", "holds(g(a),1)", "holds(g(b),1)",
                                "holds(d(a),1)", "holds(d(b),1)"})}
