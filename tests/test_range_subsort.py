"""An integer range sort under a parent sort: `count = 1..3 :: amount.`, or the
range placed by a `::` statement before or after it; the parent's members are its
objects and the range's integers. Checked against the textbook-style encoding
(sort facts and a subsort rule) solved by clingo directly."""

import clingo
import pytest

from alc.diagnostics import CompileFailed, Diagnostics
from alc.explain import query
from alc.parse import parse_literal
from alc.pipeline import compile_files
from helpers import dedent

DOMAIN = """
sorts
  item.
  amount.
  count = 1..3 :: amount.
objects
  apple, pear, plum : item.
  none, plenty : amount.
statics
  stock(item, amount).
  short(item).
  known(amount).
laws
  stock(apple, 2).
  stock(pear, none).
  stock(plum, plenty).
  short(I) if stock(I, N), count(N), N < 3.
  short(I) if stock(I, none).
  -short(I) if stock(I, plenty).
  known(A) if amount(A).
"""

TEXTBOOK = """
item(apple; pear; plum).
amount(none; plenty).
count(1..3).
amount(X) :- count(X).
stock(apple, 2). stock(pear, none). stock(plum, plenty).
short(I) :- stock(I, N), count(N), N < 3.
short(I) :- stock(I, none).
-short(I) :- stock(I, plenty).
known(A) :- amount(A).
"""

LITERALS = ["short(apple)", "short(pear)", "short(plum)", "known(none)", "known(2)", "known(3)"]


def textbook_answer(literal: str) -> str:
    control = clingo.Control(["--warn=none"])
    control.add("base", [], TEXTBOOK)
    control.ground([("base", [])])
    atoms = {str(a.symbol) for a in control.symbolic_atoms if a.is_fact}
    return "true" if literal.replace(" ", "") in atoms else "false" if f"-{literal}" in atoms else "unknown"


def compiled(tmp_path, domain, scenario="% none\n"):
    (tmp_path / "stock.al").write_text(dedent(domain), encoding="utf-8")
    (tmp_path / "s.al").write_text(scenario, encoding="utf-8")
    return compile_files(tmp_path / "stock.al", tmp_path / "s.al")


ORDERS = {
    "inline": DOMAIN,
    "after": DOMAIN.replace("  count = 1..3 :: amount.\n", "  count = 1..3.\n  count :: amount.\n"),
    "before": DOMAIN.replace("  count = 1..3 :: amount.\n", "  count :: amount.\n  count = 1..3.\n"),
}


@pytest.mark.parametrize("order", sorted(ORDERS))
@pytest.mark.parametrize("literal", LITERALS)
def test_a_range_under_a_parent_agrees_with_the_textbook_program(tmp_path, order, literal):
    program = compiled(tmp_path, ORDERS[order])
    parsed = parse_literal(literal, "<query>", Diagnostics())
    assert query(program, parsed, None).answer == textbook_answer(literal)


def test_the_parent_rule_is_written(tmp_path):
    lines = compiled(tmp_path, DOMAIN).domain.text.splitlines()
    assert "count(1..3)." in lines and "amount(X) :- count(X)." in lines


@pytest.mark.parametrize("sorts, code, line, column", [
    ("  amount.\n  count = 1..3 :: amunt.\n", "C101", 3, 19),
    ("  amount.\n  count.\n  count = 1..3 :: amount.\n", "C131", 4, 3),
    ("  amount.\n  count = 1..3 :: amount.\n  count :: amount.\n", "C131", 4, 3),
    ("  count = 1..3 :: count.\n", "C130", 2, 3),
])
def test_mistakes_are_located(tmp_path, sorts, code, line, column):
    with pytest.raises(CompileFailed) as failed:
        compiled(tmp_path, "sorts\n" + sorts)
    found = [(d.code, d.span.line, d.span.column) for d in failed.value.diagnostics.items]
    assert found == [(code, line, column)]


def test_a_range_still_takes_no_objects(tmp_path):
    with pytest.raises(CompileFailed) as failed:
        compiled(tmp_path, "sorts\n  amount.\n  count = 1..3 :: amount.\nobjects\n  lots : count.\n")
    assert [d.code for d in failed.value.diagnostics.items] == ["C111"]
