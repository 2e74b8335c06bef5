"""Preferences between defaults are transitive: `prefer da over db` and `prefer db
over dc` block dc wherever da applies and is in force. Checked against the
textbook's encoding (Gelfond and Kahl, ch. 5: `prefer/2` closed under transitivity,
`ab(D2)` where a preferred default applies), solved with clingo directly; a cycle
is C150 at the preference that closes it."""

import clingo
import pytest

from alc.diagnostics import CompileFailed
from alc.explain import query
from alc.parse import parse_literal
from alc.diagnostics import Diagnostics
from alc.pipeline import compile_files
from helpers import dedent

# Three defaults of which at most one can hold (a bird has one colour), each
# preferred over the next.
DOMAIN = """
sorts
  bird.
objects
  tweety : bird.
statics
  colour_a(bird). colour_b(bird). colour_c(bird).
laws
  false if colour_a(X), colour_b(X).
  false if colour_a(X), colour_c(X).
  false if colour_b(X), colour_c(X).
defaults
  da: colour_a(X) if bird(X).
  db: colour_b(X) if bird(X).
  dc: colour_c(X) if bird(X).
  prefer da over db.
  prefer db over dc.
"""

TEXTBOOK = """
bird(tweety).
concl(da, a). concl(db, b). concl(dc, c).
prefer(da, db). prefer(db, dc).
prefer(D1, D3) :- prefer(D1, D2), prefer(D2, D3).
col(X, C) :- bird(X), concl(D, C), not ab(D, X), not -col(X, C).
ab(D2, X) :- prefer(D1, D2), bird(X), concl(D1, C1), not ab(D1, X), not -col(X, C1).
:- col(X, C1), col(X, C2), C1 != C2.
"""

SCENARIOS = {"nothing": ("% no facts\n", ""),
             "not_a": ("laws\n  -colour_a(tweety).\n", "-col(tweety, a).")}


def textbook_answer(colour: str, facts: str) -> str:
    control = clingo.Control(["--models=0", "--warn=none"])
    control.add("base", [], TEXTBOOK + facts)
    control.ground([("base", [])])
    positive, negative = clingo.parse_term(f"col(tweety, {colour})"), clingo.Function(
        "col", [clingo.Function("tweety"), clingo.Function(colour)], False)
    models = []
    with control.solve(yield_=True) as handle:
        for model in handle:
            models.append((model.contains(positive), model.contains(negative)))
    assert models, "the textbook program has no answer set"
    return ("true" if all(p for p, _ in models) else "false" if all(n for _, n in models) else "unknown")


def compiled(tmp_path, domain, scenario):
    (tmp_path / "colours.al").write_text(dedent(domain), encoding="utf-8")
    (tmp_path / "s.al").write_text(scenario, encoding="utf-8")
    return compile_files(tmp_path / "colours.al", tmp_path / "s.al")


def answer(program, literal):
    parsed = parse_literal(literal, "<query>", Diagnostics())
    return query(program, parsed, None).answer


@pytest.mark.parametrize("scenario", sorted(SCENARIOS))
@pytest.mark.parametrize("colour", ["a", "b", "c"])
def test_transitive_preferences_agree_with_the_textbook_program(tmp_path, scenario, colour):
    text, facts = SCENARIOS[scenario]
    program = compiled(tmp_path, DOMAIN, text)
    assert answer(program, f"colour_{colour}(tweety)") == textbook_answer(colour, facts)


def test_the_implied_preference_is_its_own_rule(tmp_path):
    program = compiled(tmp_path, DOMAIN, "% no facts\n")
    rule = ("alc_ab(dc(X)) :- alc_body(dc(X)), alc_body(da(X)), not alc_ab(da(X)), not -colour_a(X).")
    assert rule in program.domain.text.splitlines()


def test_a_chain_across_files_is_completed_in_the_scenario(tmp_path):
    domain = DOMAIN.replace("  prefer db over dc.\n", "")
    program = compiled(tmp_path, domain, "defaults\n  prefer db over dc.\n")
    rule = "alc_ab(dc(X)) :- alc_body(dc(X)), alc_body(da(X)), not alc_ab(da(X)), not -colour_a(X)."
    assert rule not in program.domain.text.splitlines()
    assert rule in program.scenario.text.splitlines()
    assert answer(program, "colour_a(tweety)") == "true"


@pytest.mark.parametrize("scenario, line", [
    ("defaults\n  prefer dc over da.\n", 2),
    ("defaults\n  prefer db over da.\n", 2),
])
def test_a_cycle_is_located_at_the_preference_that_closes_it(tmp_path, scenario, line):
    with pytest.raises(CompileFailed) as failed:
        compiled(tmp_path, DOMAIN, scenario)
    [diagnostic] = failed.value.diagnostics.items
    assert (diagnostic.code, diagnostic.span.path, diagnostic.span.line, diagnostic.span.column) == \
        ("C150", str(tmp_path / "s.al"), line, 3)
