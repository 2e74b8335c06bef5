"""Functional fluents, `basic loc(block) : thing.`: exactly one value for each key at
every step, compiled to the uniqueness law the belief schemas read as categorical.
Planning, queries and explanations over them are checked against the textbook's
encoding of a multi-valued fluent (a choice of exactly one value at step 0, the
effect, inertia and uniqueness), solved by clingo directly."""

import json

import clingo
import pytest
from typer.testing import CliRunner

from alc.cli import app
from alc.diagnostics import CompileFailed
from alc.pipeline import compile_files
from alc.schema import manifest_fields
from helpers import dedent

runner = CliRunner()

DOMAIN = """
sorts
  thing.
  block, table :: thing.
objects
  a, b : block.
  tab : table.
fluents
  basic loc(block) : thing.
actions
  agent put(block, thing).
  exogenous bump(block).
laws
  put(B, L) causes loc(B, L).
  bump(B) causes loc(B, tab).
  impossible put(B, B).
  impossible put(B, L) if loc(B2, B).
  impossible put(B, B2) if loc(B3, B2), block(B2).
"""

# The same with the uniqueness law written out, and no "some value".
WRITTEN = DOMAIN.replace("  basic loc(block) : thing.\n", "  basic loc(block, thing).\n").replace(
    "laws\n", "laws\n  -loc(B, L2) if loc(B, L1), L1 != L2.\n")

TEXTBOOK = """
block(a; b). thing(X) :- block(X). thing(tab). step(0..n).
1 { holds(loc(B, L), 0) : thing(L) } 1 :- block(B).
holds(loc(B, L), I+1) :- occurs(put(B, L), I), step(I+1).
holds(loc(B, tab), I+1) :- occurs(bump(B), I), step(I+1).
-holds(loc(B, L2), I) :- holds(loc(B, L1), I), thing(L2), L1 != L2.
-holds(loc(B, L), 0) :- block(B), thing(L), not holds(loc(B, L), 0).
holds(F, I+1) :- holds(F, I), not -holds(F, I+1), step(I+1).
-holds(F, I+1) :- -holds(F, I), not holds(F, I+1), step(I+1).
:- occurs(put(B, B), I).
:- occurs(put(B, L), I), holds(loc(B2, B), I).
:- occurs(put(B, B2), I), holds(loc(B3, B2), I), block(B2).
:- obs(F, true, I), not holds(F, I).
:- obs(F, false, I), not -holds(F, I).
occurs(A, I) :- hpd(A, I).
"""

SCENARIO = """
initially
  loc(a, tab).
history
  hpd(put(b, a), 0).
"""
FACTS = "obs(loc(a, tab), true, 0). hpd(put(b, a), 0)."


def textbook_answer(atom: str, step: int) -> str:
    control = clingo.Control(["--models=0", "--warn=none", "-c", f"n={step}"])
    control.add("base", [], TEXTBOOK + FACTS)
    control.ground([("base", [])])
    wanted = clingo.parse_term(f"holds({atom}, {step})")
    values = []
    with control.solve(yield_=True) as handle:
        values = [model.contains(wanted) for model in handle]
    assert values
    return "true" if all(values) else "false" if not any(values) else "unknown"


@pytest.fixture()
def files(tmp_path):
    def write(domain=DOMAIN, scenario=SCENARIO):
        (tmp_path / "blocks.al").write_text(dedent(domain), encoding="utf-8")
        (tmp_path / "s.al").write_text(dedent(scenario), encoding="utf-8")
        return str(tmp_path / "blocks.al"), str(tmp_path / "s.al")
    return write


def run(*args):
    result = runner.invoke(app, list(args))
    assert result.exception is None or isinstance(result.exception, SystemExit), result.exception
    return result


@pytest.mark.parametrize("atom", [f"loc({b}, {l})" for b in "ab" for l in ("a", "b", "tab")])
@pytest.mark.parametrize("step", [0, 1])
def test_queries_agree_with_the_textbook_program(files, atom, step):
    result = run("query", *files(), atom, "--at", str(step), "--format", "json")
    assert result.exit_code == 0, result.output
    assert json.loads(result.stdout)["answer"] == textbook_answer(atom, step)


def test_exactly_one_value_where_the_written_law_allows_none(files):
    # b's location is open at step 0: with the law alone, b may be nowhere, and
    # `loc(b, tab)` is false in some answer set where no value holds.
    scenario = "initially\n  loc(a, tab).\n  -loc(b, tab).\n  -loc(b, a).\n"
    functional = json.loads(run("query", *files(DOMAIN, scenario), "loc(b, b)", "--format", "json").stdout)
    written = json.loads(run("query", *files(WRITTEN, scenario), "loc(b, b)", "--format", "json").stdout)
    assert functional["answer"] == "true"      # the one value left
    assert written["answer"] == "unknown"      # b, or nowhere


def test_plans_and_explanations_over_a_functional_fluent(files):
    plan = json.loads(run("plan", *files(DOMAIN, "initially\n  loc(a, tab).\n  loc(b, tab).\n"
                                                  "goal\n  loc(a, b).\n"), "--format", "json").stdout)
    assert plan["status"] == "found" and [s["actions"] for s in plan["plan"]] == [["put(a,b)"]]
    explained = json.loads(run("explain", *files(DOMAIN, "initially\n  loc(a, b).\n  loc(b, tab).\n"
                                                       "history\n  obs(loc(a, tab), true, 1).\n"),
                               "--format", "json").stdout)
    assert explained["status"] == "explained"
    assert [e["exogenous"] for e in explained["explanations"]] == [[{"action": "bump(a)", "step": 0}]]


def test_the_belief_schema_is_categorical_as_for_the_written_law(tmp_path, files):
    schemas = []
    for domain in (DOMAIN, WRITTEN):
        compiled = compile_files(*files(domain))
        schemas.append(manifest_fields(compiled.model, None)["schemas"]["put"]["variables"])
    for variables in schemas:
        [loc] = [v for v in variables if v["fluent"] == "loc"]
        assert loc["kind"] == "categorical" and loc["key"] == ["block"]
        assert loc["domain"] == {"type": "sort", "sort": "thing", "none": True}


def test_the_program_says_some_value_holds(files):
    program = compile_files(*files()).domain.text.splitlines()
    assert ":- block(X1), #count { Y : alc_holds_loc(X1, Y, alc_t) } = 0." in program


@pytest.mark.parametrize("declaration, code, column", [
    ("  defined loc(block) : thing.\n", "C152", 24),
    ("  basic loc(block) : place.\n", "C101", 22),
])
def test_mistakes_are_located(files, declaration, code, column):
    domain = DOMAIN.replace("  basic loc(block) : thing.\n", declaration)
    with pytest.raises(CompileFailed) as failed:
        compile_files(*files(domain.split("actions")[0]))
    found = [(d.code, d.span.line, d.span.column) for d in failed.value.diagnostics.items]
    assert found[0] == (code, 8, column)
