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
        ("C153", "domain.al", *at(text, "not g(X)")),
        ("C153", "domain.al", *at(text, "not -g(X)")),
        ("C153", "domain.al", *at(text, "not d(X)")),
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
    assert "d.al:16:11: C153" in result.output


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
    assert codes(text) == [("C154", "domain.al", *at(text, "plain df"))]


# --- free names ------------------------------------------------------------------

import pytest  # noqa: E402


@pytest.mark.parametrize("name", ["t", "ab", "appl", "holds", "occurs", "step", "query", "fluent",
                                  "action", "base", "check", "inf", "sup", "success", "expl"])
def test_a_fluent_an_action_an_object_and_a_rule_may_take_any_name(name):
    text = f"""
    sorts
      s.
    objects
      {name} : s.
    fluents
      basic {name}(s).
    defaults
      {name}: initially {name}(X) if s(X).
    """
    assert codes(text) == []
    action = f"""
    sorts
      s.
    actions
      agent {name}(s).
    """
    assert codes(action) == []


@pytest.mark.parametrize("name, arity", [("holds", 1), ("occurs", 3), ("step", 2), ("t", 1), ("ab", 1),
                                         ("fluent", 1), ("query", 2)])
def test_a_static_may_take_a_translation_name_of_another_arity(name, arity):
    args = ", ".join(["s"] * arity)
    assert codes(f"sorts\n  s.\nstatics\n  {name}({args}).\n") == []


@pytest.mark.parametrize("text, where", [
    ("sorts\n  step.\n", (2, 3)),
    ("sorts\n  query.\n", (2, 3)),
    ("sorts\n  s.\nstatics\n  holds(s, s).\n", (4, 3)),
    ("sorts\n  s.\nstatics\n  expl(s, s).\n", (4, 3)),
    ("sorts\n  s.\nstatics\n  success(s).\n", (4, 3)),
    ("sorts\n  alc_s.\n", (2, 3)),
])
def test_a_sort_or_static_that_the_program_would_take_for_its_own_is_c132(text, where):
    _, diagnostics = check_text(text)
    assert [(d.code, d.span.line, d.span.column) for d in diagnostics] == [("C132", *where)]


def test_an_object_named_t_keeps_its_name_in_every_part(tmp_path):
    from alc.pipeline import compile_files
    domain = write(tmp_path, "d.al", """
    sorts
      s.
    objects
      t, u : s.
    fluents
      basic f(s).
    actions
      agent go(s).
    laws
      go(t) causes f(t).
    """)
    scenario = write(tmp_path, "sc.al", "initially\n  -f(t).\n  -f(u).\ngoal\n  f(t).\n")
    compiled = compile_files(domain, scenario)
    assert "alc_holds_f(t, alc_t) :- alc_occurs_go(t, alc_t-1), alc_t > 0." in compiled.domain.text
    result = runner.invoke(app, ["plan", str(domain), str(scenario)])
    assert result.exit_code == 0 and "go(t)" in result.output


# --- anonymous variables -----------------------------------------------------------

def test_each_anonymous_variable_is_a_variable_of_its_own():
    model, diagnostics = check_text(SIGNATURE + """
    statics
      r(s, s).
    laws
      d(X) if r(X, _), r(_, X).
    """)
    assert located(diagnostics) == []
    [law] = model.constraints
    names = [v.name for c in law.node.body for v in c.atom.args]
    assert names == ["X", "_V1", "_V2", "X"]


def test_anonymous_variable_in_a_head_is_c152():
    text = SIGNATURE + """
    statics
      r(s, s).
    laws
      r(_, a) if p(a).
    defaults
      dd: r(X, _) if p(X).
    """
    assert codes(text) == [("C155", "domain.al", *at(text, "_, a")), ("C155", "domain.al", *at(text, "_) if p(X)"))]


def test_anonymous_variable_in_a_record_is_c135_and_named_as_written():
    _, diagnostics = check_text(SIGNATURE, "initially\n  f(_).\n")
    [found] = diagnostics
    assert (found.code, found.span.line, found.span.column) == ("C135", 2, 5)
    assert "`_`" in found.message


def test_anonymous_variable_only_in_a_comparison_is_c112():
    text = SIGNATURE + """
    laws
      impossible go(X) if X != _.
    """
    _, diagnostics = check_text(text)
    assert [(d.code, d.span.line, d.span.column) for d in diagnostics] == [("C112", *at(text, "_."))]
    assert "`_`" in diagnostics.items[0].message


def test_a_default_instance_leaves_anonymous_variables_out(tmp_path):
    from alc.pipeline import compile_files
    domain = write(tmp_path, "d.al", SIGNATURE + """
    statics
      r(s, s).
    defaults
      dr: p(X) if r(X, _).
    """)
    text = compile_files(domain).domain.text
    assert "alc_body(dr(X)) :- r(X, _V1)." in text
    assert "#minimize { 1@1, dr(X) : alc_appl(dr(X)), alc_t = 0 }." in text


def test_anonymous_variables_are_no_singleton_warning(tmp_path):
    def lint(body):
        domain = write(tmp_path, "d.al", SIGNATURE + f"""
        laws
          d(X) if f(X), {body}.
        """)
        return runner.invoke(app, ["lint", str(domain)]).output

    assert "singleton-variable" in lint("-g(Y)")
    assert "singleton-variable" not in lint("-g(_)")


# --- per-instance exceptions -------------------------------------------------------

EXCEPTIONS = SIGNATURE + """
    statics
      r(s, s).
    defaults
      dr: p(X) if r(X, Y).
      df: initially f(X) if s(X).
"""


def test_exceptions_name_a_default_with_one_term_per_instance_variable():
    text = EXCEPTIONS + """
      except dr(a, b).
      except dr(X, _) if q(X).
      except df(X) if g(X).
      except dr(a).
      except nothing(a).
      except dr(a, c).
      except dr(X, Y) if f(X).
    """
    assert codes(text) == [
        ("C110", "domain.al", *at(text, "dr(a).")),
        ("C142", "domain.al", *at(text, "nothing(a)")),
        ("C105", "domain.al", *at(text, "c).")),
        ("C121", "domain.al", *at(text, "except dr(X, Y) if f(X)")),
    ]


def test_an_exception_compiles_to_the_textbooks_ab(tmp_path):
    from alc.pipeline import compile_files
    domain = write(tmp_path, "d.al", EXCEPTIONS + """
      except dr(X, _) if q(X).
      except df(X) if g(X).
    """)
    text = compile_files(domain).domain.text
    assert "alc_ab(dr(X, _V1)) :- q(X), s(_V1)." in text
    assert "alc_ab(df(X)) :- alc_holds_g(X, alc_t), alc_t = 0." in text


# --- terms with function symbols ----------------------------------------------------

def test_a_rule_named_over_its_variables_names_its_instances_in_that_order():
    model, diagnostics = check_text(SIGNATURE + """
    statics
      r(s, s).
    laws
      cr(Y, X): r(X, Y) :+ p(X), q(Y).
    defaults
      d(Y, X): r(X, Y) if p(X), q(Y).
      except d(a, b).
    """)
    assert located(diagnostics) == []
    from alc.lower import instance_term
    assert [instance_term(c.node) for c in model.cr_rules + model.defaults] == ["cr(Y, X)", "d(Y, X)"]


def test_a_rule_named_over_other_terms_is_c153():
    text = SIGNATURE + """
    statics
      r(s, s).
    defaults
      d1(X): r(X, Y) if p(X), q(Y).
      d2(a): p(a).
      d3(X, X): p(X).
      d4(_): p(X).
    laws
      c1(Z): p(X) :+ q(X).
    """
    assert [c for c, *_ in codes(text)] == ["C156"] * 5
    assert codes(text)[0] == ("C156", "domain.al", *at(text, "d1"))


def test_a_function_term_as_an_argument_is_c154_where_it_stands():
    text = SIGNATURE + """
    laws
      d(X) if f(g(X)).
      impossible go(X) if X = h(a, b).
    """
    assert codes(text) == [("C157", "domain.al", *at(text, "g(X)")), ("C157", "domain.al", *at(text, "h(a, b)"))]
    _, diagnostics = check_text(SIGNATURE, "goal\n  f(k(a)).\n")
    assert [(d.code, d.span.line, d.span.column) for d in diagnostics] == [("C157", 2, 5)]


def test_a_function_term_in_a_query_is_c154(tmp_path):
    domain = write(tmp_path, "d.al", SIGNATURE)
    scenario = write(tmp_path, "s.al", "initially\n  f(a).\n")
    result = runner.invoke(app, ["query", str(domain), str(scenario), "f(g(a))"])
    assert result.exit_code == 1 and "C157" in result.output


def test_a_plain_default_is_not_among_the_manifests_applicable_rules(tmp_path):
    from alc.pipeline import compile_files
    domain = write(tmp_path, "d.al", SIGNATURE + """
    defaults
      plain dp: p(X) if s(X).
      dq: q(X) if s(X).
    """)
    reasoning = compile_files(domain).manifest()["reasoning"]
    assert [r["name"] for r in reasoning["rules"]] == ["dq"]
