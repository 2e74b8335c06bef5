"""The checker (alc/check.py): one test per diagnostic code it emits, asserting the
code and where it points (never the message wording), sort inference and the
guards it adds, and that the shipped domains check clean."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from alc import ast
from alc.check import Checked
from alc.diagnostics import CODES, CompileFailed, Diagnostics
from alc.lower import lower_domain
from alc.check import check, check_laws
from alc.parse import parse
from alc.pipeline import compile_files, parse_file

from helpers import (DOMAIN_PATH, SCENARIO_PATH, SHIPPED, RESTAURANT, at, check_text, dedent,
                     located)

# A small domain that every test below extends with a few laws. Line numbers in
# the assertions are found with at(), which reads them off the text itself.
BASE = """
sorts
  thing.
  location, robot :: thing.
  place :: location.
  area :: location.
  area :: place.
  num = 0..3.
objects
  rob1 : robot.
  l1, l2 : location.
  a1 : area.
statics
  connected(location, location).
  succ(num, num).
fluents
  basic has_location(thing, location).
  basic count(num).
  basic at(area).
  defined can_go(robot, location).
actions
  agent move(robot, location).
  agent inc.
  exogenous lock(location).
laws
"""


def laws(*lines: str) -> str:
    return dedent(BASE) + "".join(f"  {line}\n" for line in lines)


def errors(domain: str, scenario: str | None = None):
    _, diagnostics = check_text(domain, scenario)
    return located(diagnostics)


def d(code: str, where: tuple[int, int], path: str = DOMAIN_PATH):
    return (code, path, where[0], where[1])


def s(code: str, where: tuple[int, int]):
    return d(code, where, SCENARIO_PATH)


def find(model, group: str, line: int) -> Checked:
    """The checked statement of ``group`` (causal_laws, constraints, ...) on ``line``."""
    found = [c for c in getattr(model, group) if c.node.span.line == line]
    assert len(found) == 1, f"no single {group} statement on line {line}: {found}"
    return found[0]


def term(node) -> str:
    """A term as ASP text; compound terms are parenthesised."""
    if isinstance(node, (ast.Variable, ast.Constant)):
        return node.name
    if isinstance(node, ast.Integer):
        return str(node.value)
    return f"({term(node.left)}{node.op}{term(node.right)})"


def guards(checked: Checked) -> list[tuple[str, str]]:
    return [(g.sort, term(g.term)) for g in checked.guards]


def test_base_domain_is_clean():
    assert errors(BASE) == []


# --- undeclared names --------------------------------------------------------

def test_undeclared_sort_in_objects_signature_and_parents():
    text = dedent("""
        sorts
          thing.
          robot :: entity.
        objects
          rob1 : robt.
        fluents
          basic at(robot, widget).
        """)
    assert errors(text) == [d("C101", at(text, "entity")), d("C101", at(text, "robt")),
                            d("C101", at(text, "widget"))]


def test_undeclared_sort_help_names_the_close_sort():
    text = laws().replace("basic at(area).", "basic at(aera).")
    _, diagnostics = check_text(text)
    [diagnostic] = diagnostics.items
    assert located([diagnostic]) == [d("C101", at(text, "aera"))]
    assert "`area`" in diagnostic.help


def test_undeclared_sort_of_a_scenario_object():
    scenario = "objects\n  r2 : robt.\n"
    assert errors(BASE, scenario) == [s("C101", at(scenario, "robt"))]


def test_undeclared_static_in_a_body():
    text = laws("has_location(R, L2) if has_location(R, L1), conected(L1, L2).")
    _, diagnostics = check_text(text)
    assert located(diagnostics) == [d("C104", at(text, "conected"))]
    assert "`connected`" in diagnostics.items[0].help


def test_undeclared_fluent_in_a_scenario():
    scenario = "initially\n  has_locaton(rob1, l1).\nhistory\n  obs(at_area(a1), true, 0).\n"
    _, diagnostics = check_text(BASE, scenario)
    assert located(diagnostics) == [s("C103", at(scenario, "has_locaton")),
                                    s("C103", at(scenario, "at_area"))]
    assert diagnostics.items[0].help == "did you mean `has_location`?"


def test_typo_in_a_causal_head_suggests_the_fluent():
    text = laws("move(R, L) causes has_locaton(R, L).")
    _, diagnostics = check_text(text)
    [diagnostic] = diagnostics.items
    assert diagnostic.code == "C103"  # the effect of a causal law can only be a fluent
    assert (diagnostic.span.line, diagnostic.span.column) == at(text, "has_locaton")
    assert diagnostic.help == "did you mean `has_location`?"


def test_undeclared_action():
    text = laws("mve(R, L) causes has_location(R, L).", "impossible moev(R, L).")
    _, diagnostics = check_text(text, "history\n  hpd(mvoe(rob1, l1), 0).\n")
    assert located(diagnostics) == [d("C102", at(text, "mve")), d("C102", at(text, "moev")),
                                    s("C102", (2, 7))]
    assert all(x.help == "did you mean `move`?" for x in diagnostics)


def test_undeclared_constant_and_its_help():
    text = laws("connected(l1, l3).", "-has_location(rob2, l1) if has_location(rob1, l1).")
    _, diagnostics = check_text(text)
    assert located(diagnostics) == [d("C105", at(text, "l3")), d("C105", at(text, "rob2"))]
    assert "`rob1`" in diagnostics.items[1].help


def test_lower_case_variable_is_an_undeclared_constant_suggesting_the_variable():
    # The restaurant domain with the classic slip: variables written in lower case.
    text = RESTAURANT.read_text(encoding="utf-8") + "\nlaws\n  move(r, l) causes has_location(r, l).\n"
    diagnostics = Diagnostics()
    check(_parse(text), None, diagnostics)
    line = text.count("\n")
    assert [(x.code, x.span.line, x.span.column) for x in diagnostics] == [
        ("C105", line, 8), ("C105", line, 11), ("C105", line, 34), ("C105", line, 37)]
    assert "`R`" in diagnostics.items[0].help
    assert "`L`" in diagnostics.items[1].help


def _parse(text: str) -> ast.Document:
    diagnostics = Diagnostics()
    document = parse(text, DOMAIN_PATH, diagnostics)
    assert not diagnostics.items
    return document


# --- arity and sorts of arguments ---------------------------------------------

def test_wrong_arity_of_fluent_action_static_and_sort_literal():
    text = laws("move(R) causes has_location(R, l1).",
                "can_go(R, L) if has_location(R), connected(L, L, L).",
                "impossible inc(R) if robot(R, L).")
    assert errors(text) == [d("C110", at(text, "move(R)")), d("C110", at(text, "has_location(R)")),
                            d("C110", at(text, "connected(L, L, L)")), d("C110", at(text, "inc(R)")),
                            d("C110", at(text, "robot(R, L)"))]


def test_constant_of_the_wrong_sort_in_an_argument():
    text = laws("move(R, L) causes has_location(R, rob1).", "count(7).", "at(l1).")
    assert errors(text) == [d("C111", at(text, "rob1).")), d("C111", at(text, "7")),
                            d("C111", at(text, "l1)."))]


def test_object_of_an_integer_range_sort():
    text = laws().replace("  a1 : area.\n", "  a1 : area.\n  big : num.\n")
    assert errors(text) == [d("C111", at(text, "big"))]


def test_variable_only_in_a_comparison_is_uninferable():
    text = laws("move(R, L) causes has_location(R, L) if L != L2.")
    assert errors(text) == [d("C112", at(text, "L2"))]


def test_variable_only_in_arithmetic_is_uninferable():
    # Bug fixed in check.py: such a variable was never seen, so the rule was
    # accepted and lowered unsafe (clingo: "unsafe variables").
    text = laws("inc causes count(X+1).", "inc causes count(1) if count(0), Y + 1 > 2.")
    assert errors(text) == [d("C112", at(text, "X+1")), d("C112", at(text, "Y + 1"))]


def test_variable_used_at_incompatible_sorts():
    text = laws("move(R, L) causes has_location(L, R).")
    assert errors(text) == [d("C113", at(text, "R"))]


def test_integer_and_symbol_sorts_conflict():
    text = laws("can_go(R, L) if has_location(R, L), count(L).")
    assert errors(text) == [d("C113", at(text, "L)"))]


def test_arithmetic_on_symbols():
    text = laws("inc causes count(rob1 + 1).", "move(R, L) causes count(L + 1).")
    assert errors(text) == [d("C114", at(text, "rob1 + 1")), d("C114", at(text, "L + 1"))]


# --- the kinds of names in laws -------------------------------------------------

def test_causal_head_must_be_a_basic_fluent():
    text = laws("move(R, L) causes can_go(R, L).", "move(R, L) causes connected(L, L).")
    assert errors(text) == [d("C120", at(text, "can_go(R, L).")), d("C120", at(text, "connected(L, L)."))]


def test_static_whose_body_has_fluents():
    text = laws("connected(L, L2) if has_location(R, L), has_location(R, L2).")
    assert errors(text) == [d("C121", at(text, "connected(L, L2)"))]


def test_static_rule_over_statics_is_fine():
    assert errors(laws("connected(X, Y) if connected(Y, X).", "succ(X, X+1) if num(X).")) == []


def test_negated_defined_fluent_in_a_head():
    text = laws("-can_go(R, L) if has_location(R, L).")
    assert errors(text) == [d("C122", at(text, "-can_go"))]


def test_action_in_the_head_or_body_of_a_state_constraint():
    text = laws("move(R, L) if has_location(R, L).", "has_location(R, L) if move(R, L).",
                "inc causes move(rob1, l1).")
    assert errors(text) == [d("C123", at(text, "move(R, L) if")), d("C123", at(text, "move(R, L).")),
                            d("C123", at(text, "move(rob1, l1)"))]


def test_fluent_or_static_where_an_action_belongs():
    text = laws("has_location(R, L) causes at(a1).", "impossible connected(L, L).")
    scenario = "history\n  hpd(count(1), 0).\n"
    assert errors(text, scenario) == [d("C124", at(text, "has_location(R, L) causes")),
                                      d("C124", at(text, "connected(L, L)")),
                                      s("C124", at(scenario, "count"))]


def test_static_or_action_where_a_fluent_belongs():
    # An action in an initial fact or observation was C123 (whose message speaks of
    # a law's head); the registry says C125: "a static or action where a fluent belongs".
    scenario = dedent("""
        initially
          connected(l1, l2).
        history
          obs(move(rob1, l1), true, 0).
        """)
    assert errors(BASE, scenario) == [s("C125", at(scenario, "connected")),
                                      s("C125", at(scenario, "move"))]


# --- the sort hierarchy and declarations ----------------------------------------

def test_cycle_in_the_sort_hierarchy():
    text = "sorts\n  a :: b.\n  b :: c.\n  c :: a.\n"
    assert [x[0] for x in errors(text)] == ["C130"]
    [(_, _, line, _)] = errors(text)
    assert line in (2, 3, 4)
    assert errors("sorts\n  a :: a.\n") == [d("C130", (2, 3))]


def test_cycle_is_reported_once_and_does_not_hang_inference():
    text = "sorts\n  a.\n  b :: a.\n  a :: b.\nobjects\n  x : b.\nfluents\n  basic f(a).\nlaws\n  f(x) if f(x).\n"
    found = [x[0] for x in errors(text)]
    # Which edge of the cycle is dropped decides whether `x` is still an `a`
    # (here it is not, so f(x) gets C111 too); the cycle itself is reported once.
    assert found[0] == "C130" and found.count("C130") == 1


def test_duplicate_declarations():
    text = dedent("""
        sorts
          thing.
          thing.
          robot :: thing.
          robot :: thing.
        objects
          r1 : robot.
          r1 : thing.
        fluents
          basic f.
          defined f.
          basic thing.
        actions
          agent f(thing).
        """)
    assert errors(text) == [d("C131", (3, 3)), d("C131", (5, 3)), d("C131", (8, 3)),
                            d("C131", (11, 11)), d("C131", (12, 9)), d("C131", (14, 9))]


def test_scenario_object_that_the_domain_already_declares():
    scenario = "objects\n  rob2 : robot.\n  rob1 : robot.\n"
    assert errors(BASE, scenario) == [s("C131", (3, 3))]


def test_multiple_parents_over_two_statements_are_not_duplicates():
    model, diagnostics = check_text(BASE)
    assert not diagnostics.items
    assert model.signature.sorts["area"].parents == ("location", "place")
    assert model.signature.is_subsort("area", "place")
    assert "a1" in model.signature.members("place")
    assert "a1" in model.signature.members("thing")
    rules = [r for block in lower_domain(model).sorts for r in block.rules]
    assert "location(X) :- area(X)." in rules and "place(X) :- area(X)." in rules


# The compiler's prefix and the keywords name nothing; the textbook's `t`, `holds`,
# `step`, ... may name a fluent, an action or an object (tests/test_textbook_checks.py),
# and only a sort or a static of the arity of the program's own is refused.
@pytest.mark.parametrize("name", ["alc_robot", "alc_", "not", "plain", "except"])
def test_reserved_names(name):
    for text, where in [
        (f"sorts\n  {name}.\n", (2, 3)),
        (f"sorts\n  thing.\nobjects\n  {name} : thing.\n", (4, 3)),
        (f"fluents\n  basic {name}.\n", (2, 9)),
        (f"sorts\n  x.\nactions\n  agent {name}(x).\n", (4, 9)),
        (f"sorts\n  x.\nstatics\n  {name}(x).\n", (4, 3)),
    ]:
        assert errors(text) == [d("C132", where)], text


def test_empty_range():
    text = "sorts\n  n = 3..1.\n"
    assert errors(text) == [d("C133", (2, 3))]


# --- what belongs in a domain, what in a scenario -----------------------------------

def test_scenario_statements_in_a_domain_file():
    text = dedent(BASE).replace("laws\n", "initially\n  at(a1).\nhistory\n  hpd(inc, 0).\n"
                                        "goal\n  count(3).\nlaws\n")
    assert errors(text) == [d("C134", at(text, "at(a1)")), d("C134", at(text, "hpd")),
                            d("C134", at(text, "count(3)"))]


def test_declarations_and_laws_in_a_scenario_file():
    scenario = dedent("""
        sorts
          extra.
        fluents
          basic g.
        objects
          l3 : location.
        laws
          connected(l1, l3).
          move(R, L) causes has_location(R, L).
          -at(a1) if at(a1).
          impossible inc.
        """)
    model, diagnostics = check_text(BASE, scenario)
    assert located(diagnostics) == [s("C134", at(scenario, "extra")), s("C134", at(scenario, "basic g")),
                                    s("C134", at(scenario, "move(R, L)")), s("C134", at(scenario, "-at")),
                                    s("C134", at(scenario, "impossible"))]
    # objects and static facts are allowed in a scenario
    assert "l3" in model.signature.constants
    assert len(model.statics) == 1


def test_a_sort_in_a_head():
    text = laws("location(l1).")
    assert errors(text) == [d("C134", at(text, "location(l1)"))]


def test_non_ground_scenario_statements():
    scenario = dedent("""
        initially
          has_location(R, l1).
        history
          obs(at(A), true, 0).
          hpd(move(rob1, L), 0).
        """)
    assert errors(BASE, scenario) == [s("C135", at(scenario, "R")), s("C135", at(scenario, "A)")),
                                      s("C135", at(scenario, "L)"))]


def test_goal_may_have_variables():
    model, diagnostics = check_text(BASE, "goal\n  has_location(rob1, L), at(L).\n")
    assert not diagnostics.items
    [goal] = model.goals
    assert dict(goal.sorts) == {"L": ("area",)}
    assert guards(goal) == []


# --- every error, and no cascades -------------------------------------------------

def test_every_error_in_a_file_is_reported():
    text = laws("move(R, L) causes has_locaton(R, L).",       # C103
                "impossible mve(R).",                          # C102
                "connected(l1, rob1).",                        # C111
                "-can_go(R, L) if has_location(R, L).",        # C122
                "move(R, L) causes has_location(R, L) if L != L2.")  # C112
    assert [x[0] for x in errors(text)] == ["C103", "C102", "C111", "C122", "C112"]


def test_errors_in_domain_and_scenario_are_all_reported():
    scenario = "initially\n  has_location(rob2, l1).\ngoal\n  at(l1).\n"
    text = laws("move(R, L) causes has_location(R, L) if L != L2.")
    assert errors(text, scenario) == [d("C112", at(text, "L2")), s("C105", (2, 16)), s("C111", (4, 6))]


def test_no_cascade_from_an_undeclared_or_misused_atom():
    # Bug fixed in check.py: the variables of an undeclared atom (or one with the
    # wrong arity) were also reported as uninferable (C112).
    text = laws("impossible mve(R, L).", "impossible inc if count(X, Y).",
                "has_location(R, L) if connect(R, L).")
    assert [x[0] for x in errors(text)] == ["C102", "C110", "C104"]


def test_undeclared_sort_does_not_cascade_into_laws():
    text = "sorts\n  thing.\nfluents\n  basic at(plaec).\nactions\n  agent go(plaec).\nlaws\n  go(X) causes at(X).\n"
    assert errors(text) == [d("C101", (4, 12)), d("C101", (6, 12))]


# --- sort inference and guards --------------------------------------------------

def test_uniqueness_law_infers_location_and_guards_it():
    text = laws("-has_location(T, L2) if has_location(T, L1), L1 != L2.")
    model, diagnostics = check_text(text)
    assert not diagnostics.items
    law = find(model, "constraints", text.count("\n"))
    assert dict(law.sorts) == {"T": ("thing",), "L1": ("location",), "L2": ("location",)}
    # L2 appears only in the head and a comparison: it needs location(L2);
    # T and L1 are bound by the body atom, which guarantees their sorts.
    assert guards(law) == [("location", "L2")]
    # A uniqueness law: lowered linearly (some value, at most one, false elsewhere).
    some, elsewhere, at_most_one = lower_domain(model, framed=False).constraints[-1].rules
    assert some.startswith("alc_unique_0(T, alc_t) :- ") and "alc_holds_has_location(T, L1, alc_t)" in some
    assert elsewhere.startswith("-alc_holds_has_location(T, L2, alc_t) :- ")
    assert "location(L2)" in elsewhere and "not alc_holds_has_location(T, L2, alc_t)" in elsewhere
    # L1 is bound by the fluent's atom, whose declaration makes it a location already.
    assert "#count { L1 : alc_holds_has_location(T, L1, alc_t) } > 1" in at_most_one
    # Framed and keyed (no law concludes has_location), falsity elsewhere is absence:
    # the old value's inertia stops when another value is caused.
    # The count needs no atom for "some value": the keys range over their sorts.
    framed = lower_domain(model)
    assert framed.constraints[-1].rules == (
        ":- thing(T), #count { L1 : alc_holds_has_location(T, L1, alc_t) } > 1.",)
    rules = [r for b in framed.inertia for r in b.rules]
    # The atom at t-1 ranges over the declared sorts: no guards, and no condition
    # on the value, whose sort the law does not narrow.
    assert "alc_holds_has_location(X1, X2, alc_t) :- alc_holds_has_location(X1, X2, alc_t-1); " \
           "not -alc_holds_has_location(X1, X2, alc_t); not alc_moved_0(X1, alc_t); alc_t > 0." in rules
    # The textbook rule, as lowered for a law that is not a uniqueness law.
    [rule] = lower_domain(model, linear_uniqueness=False).constraints[-1].rules
    assert rule.startswith("-alc_holds_has_location(T, L2, alc_t) :- ")
    body = rule.split(":-", 1)[1]
    assert "location(L2)" in body and "location(L1)" not in body and "thing(T)" not in body


def test_sort_literal_narrows_a_variable():
    text = laws("-has_location(T, L2) if has_location(T, L1), place(L1), place(L2), L1 != L2.")
    model, diagnostics = check_text(text)
    assert not diagnostics.items
    law = find(model, "constraints", text.count("\n"))
    assert dict(law.sorts) == {"T": ("thing",), "L1": ("place",), "L2": ("place",)}
    assert guards(law) == []


def test_narrower_head_sort_adds_a_guard():
    text = laws("can_go(R, L) if has_location(R, L).")
    model, _ = check_text(text)
    law = find(model, "constraints", text.count("\n"))
    assert dict(law.sorts) == {"R": ("robot",), "L": ("location",)}
    assert guards(law) == [("robot", "R")]


def test_variable_of_a_subsort_and_its_parents():
    text = laws("-at(L) if has_location(R, L), place(L), location(L).")
    model, _ = check_text(text)
    law = find(model, "constraints", text.count("\n"))
    assert dict(law.sorts)["L"] == ("area",)
    assert guards(law) == [("area", "L")]


def test_no_guard_where_a_binding_atom_guarantees_the_sort():
    text = laws("move(R, L) causes has_location(R, L).",
                "has_location(T, L) if at(L), has_location(T, L2), L != L2.")
    model, diagnostics = check_text(text)
    assert not diagnostics.items
    causal = find(model, "causal_laws", text.count("\n") - 1)
    assert dict(causal.sorts) == {"R": ("robot",), "L": ("location",)}
    assert guards(causal) == []
    constraint = find(model, "constraints", text.count("\n"))
    assert dict(constraint.sorts)["L"] == ("area",)
    assert guards(constraint) == []


def test_every_action_of_an_impossibility_binds():
    # Executability conditions are lowered as `:- occurs(a1, I), ..., body.`, so the
    # occurs atoms guarantee the sorts of their arguments.
    text = laws("impossible move(R, L) if has_location(R, L).",
                "impossible move(R, L), move(R, L2) if L != L2.",
                "impossible move(R, R2).")
    model, _ = check_text(text)
    last = text.count("\n")
    for line in (last - 2, last - 1, last):
        assert guards(find(model, "impossibles", line)) == []


def test_integer_range_with_arithmetic_guards_the_compound_term():
    text = laws("inc causes count(X+1) if count(X).", "succ(X, X+1) if num(X).")
    model, diagnostics = check_text(text)
    assert not diagnostics.items
    last = text.count("\n")
    causal = find(model, "causal_laws", last - 1)
    assert dict(causal.sorts) == {"X": ("num",)}
    assert guards(causal) == [("num", "(X+1)")]
    static = find(model, "statics", last)
    assert guards(static) == [("num", "(X+1)")]
    [rule] = lower_domain(model).causal_laws[-1].rules
    assert rule.startswith("alc_holds_count((X+1), alc_t) :- ")
    body = rule.split(":-", 1)[1]
    assert "num((X+1))" in body and "num(X)" not in body


def test_restaurant_laws_are_inferred_as_the_paper_means():
    diagnostics = Diagnostics()
    document = parse_file(RESTAURANT, diagnostics)
    model = check(document, None, diagnostics)
    assert not diagnostics.items
    lines = document.text.splitlines()

    def line_of(prefix: str) -> int:
        return next(i for i, text in enumerate(lines, start=1) if text.strip().startswith(prefix))

    unique = find(model, "constraints", line_of("-has_location(Th, L2) if"))
    assert dict(unique.sorts) == {"Th": ("thing",), "L1": ("place",), "L2": ("place",)}
    assert guards(unique) == []
    carried = find(model, "constraints", line_of("has_location(O, L) if"))
    assert dict(carried.sorts) == {"O": ("object",), "R": ("robot",), "L": ("location",)}
    assert guards(carried) == []
    seat = find(model, "causal_laws", line_of("seat_person("))
    assert dict(seat.sorts)["L"] == ("location",)
    assert guards(seat) == []
    one_in_hand = find(model, "constraints", line_of("-in_hand(R, O2)"))
    assert guards(one_in_hand) == [("object", "O2")]


# --- S107 (from reading files) and the shipped domains --------------------------------

def test_unreadable_file(tmp_path):
    bad = tmp_path / "bad.al"
    bad.write_bytes(b"sorts\n  th\xffing.\n")
    with pytest.raises(CompileFailed) as failure:
        compile_files(bad)
    assert [(x.code, x.span.line, x.span.column) for x in failure.value.diagnostics] == [("S107", 2, 5)]
    with pytest.raises(CompileFailed) as failure:
        compile_files(tmp_path / "missing.al")
    assert [(x.code, x.span.line, x.span.column) for x in failure.value.diagnostics] == [("S107", 1, 1)]


@pytest.mark.parametrize("domain, scenario", SHIPPED,
                         ids=[f"{d.stem}+{s.stem if s else '-'}" for d, s in SHIPPED])
def test_shipped_domains_check_clean(domain, scenario):
    diagnostics = Diagnostics()
    domain_doc = parse_file(domain, diagnostics)
    scenario_doc = parse_file(scenario, diagnostics) if scenario else None
    check(domain_doc, scenario_doc, diagnostics)
    assert diagnostics.items == []
    compiled = compile_files(domain, scenario)
    assert compiled.domain.text


def test_every_code_used_here_is_registered():
    # The codes asserted above exist in the registry (a typo there would pass silently).
    used = set(re.findall(r'"([CS]1\d\d)"', Path(__file__).read_text(encoding="utf-8")))
    assert used <= set(CODES)
    # every C1xx code of the original registry (C101..C135) has a test here
    assert {code for code in CODES if "C101" <= code <= "C135"} <= used


def test_more_laws_checked_against_a_model_report_what_a_whole_check_does():
    # alc.check.check_laws, which the language server uses after an edit: the laws
    # checked against the model of the declarations, with no declaring again.
    text = (Path(__file__).parent.parent / "domains" / "restaurant" / "restaurant.al").read_text(encoding="utf-8")
    text += "\nlaws\n  move(R, L) causes has_locaton(R, L).\n  impossible pickup(R, O) if in_hand(R, 3).\n"
    whole = Diagnostics()
    document = parse(text, "restaurant.al", whole)
    check(document, None, whole)
    laws = tuple(item for item in document.items
                 if isinstance(item, (ast.CausalLaw, ast.StateConstraint, ast.Impossible, ast.Constraint))
                 and item.span.line > text.count("\n") - 2)
    rest = tuple(item for item in document.items if item not in laws)
    found = Diagnostics()
    model = check(ast.Document("restaurant.al", text, rest), None, found)
    assert not found.items
    check_laws(model, ast.Document("restaurant.al", text, laws), found)
    assert found.sorted() == whole.sorted() and len(found.items) == 2
    assert len(model.causal_laws) == len(check(document, None, Diagnostics()).causal_laws)


def test_integers_beyond_clingos_32_bits():
    # gringo would wrap them around without a word; the range's bounds (and one of
    # 2147483647, where gringo's interval never ends), a term (in an argument, a
    # comparison and arithmetic) and a step are reported, each once, and the uses
    # of a range with a bad bound are not reported again. Zeros in front are no
    # digits of the value.
    huge = "9" * 5000   # more digits than Python reads as an int
    text = dedent(BASE).replace("num = 0..3.", f"num = 0..{huge}.\n  top = 0..2147483647.\n"
                                               "  low = -2147483648..-0000000000002147483647.") \
        + "  inc causes count(X) if count(Y), X = Y + 2147483648.\n  false if count(X), X > 4294967296.\n" \
        + "  -count(2147483648) if count(0).\n  false if count(000000000000003).\n"
    scenario = dedent("""
        history
          hpd(inc, 2147483648).
          obs(count(0), true, 000000000000002).
        """)
    assert sorted(errors(text, scenario)) == sorted([
        d("C136", at(text, f"num = 0..{huge}.")), d("C136", at(text, "top = 0..2147483647.")),
        d("C136", at(text, "2147483648.\n  false")), d("C136", at(text, "4294967296")),
        d("C136", at(text, "2147483648) if")), s("C136", at(scenario, "hpd(inc, 2147483648)."))])

def test_a_range_too_large_to_ground():
    # Its members would be listed, and ground for every fluent over it: reported
    # once, at the range, not at its uses; a million values are allowed.
    text = dedent(BASE).replace("num = 0..3.", "num = 0..2147483646.\n  mid = 1..1000000.")
    assert errors(text + "  count(3) if count(2).\n") == [d("C137", at(text, "num = 0..2147483646."))]
