"""The checks on the textbook's constructs (default negation, plain defaults,
per-instance exceptions, free names, anonymous variables): diagnostic codes and
where they point, and the command line's exit code for them."""

from __future__ import annotations

from typer.testing import CliRunner

from alc.cli import app

from helpers import at, check_text, located, write

runner = CliRunner()

SIGNATURE = """
    sorts
      s.
    objects
      a, b : s.
    statics
      p(s).
      q(s).
    fluents
      basic f(s).
      basic g(s).
      defined d(s).
    actions
      agent go(s).
"""


def codes(text: str, scenario: str | None = None) -> list[tuple[str, str, int, int]]:
    _, diagnostics = check_text(text, scenario)
    return located(diagnostics)


# --- default negation ------------------------------------------------------------

def test_not_is_allowed_where_the_textbook_writes_it():
    laws = SIGNATURE + """
    laws
      p(X) if not q(X).
      d(X) if not f(X), not -g(X), not q(X).
      impossible go(X) if not p(X), not f(X).
      false if not d(X), f(X).
      go(X) causes f(X) if not p(X).
      f(X) if g(X), not q(X).
      r: q(X) :+ not p(X).
    defaults
      dq: -q(X) if s(X), not p(X) unless f(X).
      df: initially f(X) if not g(X), not s(X).
    """
    assert codes(laws) == []


def test_not_on_a_fluent_in_a_causal_law_or_a_basic_state_constraint_is_c150():
    text = SIGNATURE + """
    laws
      go(X) causes f(X) if not g(X).
      f(X) if not -g(X).
      -f(X) if d(X), not d(X).
    """
    assert codes(text) == [
        ("C150", "domain.al", *at(text, "not g(X)")),
        ("C150", "domain.al", *at(text, "not -g(X)")),
        ("C150", "domain.al", *at(text, "not d(X)")),
    ]


def test_not_binds_no_variable_but_its_sort_guards_it():
    model, diagnostics = check_text(SIGNATURE + """
    laws
      p(X) if not q(X).
    """)
    assert located(diagnostics) == []
    [rule] = model.statics
    assert [(g.sort, g.term.name) for g in rule.guards] == [("s", "X")]


def test_not_on_a_fluent_becomes_its_complement():
    model, _ = check_text(SIGNATURE + """
    laws
      d(X) if not f(X), not -g(X).
    """)
    [law] = model.constraints
    assert [(c.atom.name, c.negated) for c in law.node.body] == [("f", True), ("g", False)]


def test_misplaced_not_exits_with_1_and_a_location(tmp_path):
    domain = write(tmp_path, "d.al", SIGNATURE + """
    laws
      f(X) if not g(X).
    """)
    result = runner.invoke(app, ["compile", str(domain), "-o", str(tmp_path / "out")])
    assert result.exit_code == 1
    assert "d.al:16:11: C150" in result.output


# --- plain defaults --------------------------------------------------------------

def test_a_plain_default_compiles_to_the_textbook_default_alone(tmp_path):
    from alc.pipeline import compile_files
    domain = write(tmp_path, "d.al", SIGNATURE + """
    defaults
      plain dp: p(X) if s(X) unless q(X).
      dq: q(X) if s(X).
      prefer dp over dq.
    """)
    program = compile_files(domain).domain.text
    rules = [line for line in program.splitlines() if "dp(" in line and not line.startswith("%")]
    assert rules == [
        "alc_body(dp(X)) :- s(X).",
        "alc_ab(dp(X)) :- alc_body(dp(X)), not -q(X).",
        "p(X) :- alc_body(dp(X)), not alc_ab(dp(X)), not -p(X).",
        "alc_ab(dq(X)) :- alc_body(dq(X)), alc_body(dp(X)), not alc_ab(dp(X)), not -p(X).",
    ]


def test_a_program_with_plain_defaults_only_is_not_optimised():
    model, _ = check_text(SIGNATURE + """
    defaults
      plain dp: p(X) if s(X).
    """)
    assert model.defaults and not model.restoring


def test_a_plain_default_about_the_initial_state_is_c151():
    text = SIGNATURE + """
    defaults
      plain df: initially f(X) if s(X).
    """
    assert codes(text) == [("C151", "domain.al", *at(text, "plain df"))]
