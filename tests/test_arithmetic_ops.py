"""Integer division `/`, remainder `\\` and absolute value `|t|`: clingo's
semantics, C139's bounds over them, C151, and a clock domain checked against the
textbook's encoding of it solved by clingo directly."""

import json

import clingo
import pytest
from typer.testing import CliRunner

from alc.intervals import bounds
from alc.cli import app
from alc.diagnostics import CompileFailed
from alc.pipeline import compile_files
from helpers import dedent

runner = CliRunner()


def clingo_values(op: str, left: range, right: range) -> set[int]:
    """What clingo computes for ``a op b`` over the ranges (undefined ones dropped)."""
    text = f"v(A {op} B) :- A = {left.start}..{left.stop - 1}, B = {right.start}..{right.stop - 1}."
    if op == "||":
        text = f"v(|A|) :- A = {left.start}..{left.stop - 1}."
    control = clingo.Control(["--warn=none"])
    control.add("base", [], text)
    control.ground([("base", [])])
    return {a.symbol.arguments[0].number for a in control.symbolic_atoms.by_signature("v", 1)}


@pytest.mark.parametrize("op", ["/", "\\", "||"])
@pytest.mark.parametrize("left, right", [((-7, 7), (-3, 3)), ((2, 9), (-4, -1)), ((-9, -2), (1, 4)),
                                         ((-5, 0), (0, 2)), ((0, 0), (-2, 5)), ((3, 3), (3, 3))])
def test_the_bounds_hold_clingos_values(op, left, right):
    # Tight for the quotient and the absolute value, whose bounds C139 reads; the
    # remainder's within both the dividend's and the divisor's, which never overflow.
    values = clingo_values(op, range(left[0], left[1] + 1), range(right[0], right[1] + 1))
    low, high = bounds(op, left, right)
    assert low <= min(values) and max(values) <= high
    if op != "\\":
        assert (low, high) == (min(values), max(values))


def compile_text(tmp_path, domain):
    (tmp_path / "d.al").write_text(dedent(domain), encoding="utf-8")
    return compile_files(tmp_path / "d.al", None)


def codes(tmp_path, laws, sorts="  n = 0..3.\n  d = -1..1.\n"):
    domain = f"sorts\n{sorts}statics\n  w(n).\n  v(d).\nlaws\n{laws}"
    try:
        compile_text(tmp_path, domain)
    except CompileFailed as failed:
        return [(d.code, d.span.line, d.span.column) for d in failed.diagnostics.items]
    return []


@pytest.mark.parametrize("laws, expected", [
    ("  w(N / 2) if w(N).\n", []),
    ("  w(N \\ 3) if w(N).\n", []),
    ("  w(|N - 3|) if w(N).\n", []),
    ("  w(N / 0) if w(N).\n", [("C151", 8, 9)]),
    ("  w(N \\ (2 - 2)) if w(N).\n", [("C151", 8, 10)]),
    ("  w(N / D) if w(N), v(D).\n", []),       # D may be 0 there: those instances are dropped
])
def test_division_by_zero(tmp_path, laws, expected):
    assert codes(tmp_path, laws) == expected


def test_the_least_integer_by_minus_one_is_refused(tmp_path):
    sorts = "  n = -2147483648..-2147483647.\n  d = -1..1.\n"
    assert codes(tmp_path, "  w(N / D) if w(N), v(D).\n", sorts) == [("C139", 8, 5)]
    assert codes(tmp_path, "  w(N \\ D) if w(N), v(D).\n", sorts) == [("C139", 8, 5)]
    assert codes(tmp_path, "  w(|N| - 2147483647) if w(N).\n", sorts) == [("C139", 8, 5)]
    assert codes(tmp_path, "  w(N / 2) if w(N).\n", sorts) == []


# A clock of twelve hours that a tick moves on five; an hour is even, or late
# (three hours or more from six, either way).
CLOCK = """
sorts
  hour = 0..11.
fluents
  basic time(hour).
  defined even.
  defined far.
actions
  agent tick.
laws
  tick causes time((H + 5) \\ 12) if time(H).
  -time(H2) if time(H1), H1 != H2.
  even if time(H), H \\ 2 = 0.
  far if time(H), |H - 6| / 3 >= 1.
"""

SCENARIO = """
initially
  time(9).
history
  hpd(tick, 0).
  hpd(tick, 1).
  hpd(tick, 2).
"""

TEXTBOOK = """
hour(0..11). step(0..3).
holds(time((H+5)\\12), I+1) :- occurs(tick, I), holds(time(H), I), step(I+1).
-holds(time(H2), I) :- holds(time(H1), I), hour(H2), H1 != H2.
holds(even, I) :- holds(time(H), I), H\\2 = 0.
holds(far, I) :- holds(time(H), I), |H-6|/3 >= 1.
holds(time(H), I+1) :- holds(time(H), I), not -holds(time(H), I+1), step(I+1).
-holds(time(H), I+1) :- -holds(time(H), I), not holds(time(H), I+1), step(I+1).
occurs(tick, 0). occurs(tick, 1). occurs(tick, 2).
holds(time(9), 0). -holds(time(H), 0) :- hour(H), H != 9.
"""


def textbook_holds() -> set[str]:
    control = clingo.Control(["--warn=none"])
    control.add("base", [], TEXTBOOK)
    control.ground([("base", [])])
    with control.solve(yield_=True) as handle:
        [atoms] = [[str(s) for s in m.symbols(atoms=True) if s.name == "holds" and s.positive] for m in handle]
    return set(atoms)


@pytest.mark.parametrize("fluent", [f"time({h})" for h in range(12)] + ["even", "far"])
def test_the_clock_agrees_with_the_textbook_program(tmp_path, fluent):
    (tmp_path / "clock.al").write_text(dedent(CLOCK), encoding="utf-8")
    (tmp_path / "ticks.al").write_text(dedent(SCENARIO), encoding="utf-8")
    expected = textbook_holds()
    for step in range(4):
        result = runner.invoke(app, ["query", str(tmp_path / "clock.al"), str(tmp_path / "ticks.al"), fluent,
                                     "--at", str(step), "--format", "json"])
        assert result.exit_code == 0, result.output
        wanted = "true" if f"holds({fluent},{step})" in expected else "false"
        assert json.loads(result.stdout)["answer"] == wanted, (fluent, step)


def test_the_operators_reach_the_program_as_clingo_writes_them(tmp_path):
    program = compile_text(tmp_path, CLOCK).domain.text
    assert "alc_holds_time(((H+5)\\12), alc_t) :- alc_occurs_tick(alc_t-1), alc_holds_time(H, alc_t-1), alc_t > 0, " \
           "hour(((H+5)\\12))." in program
    assert "alc_holds_far(alc_t) :- alc_holds_time(H, alc_t), (|(H-6)|/3) >= 1." in program
