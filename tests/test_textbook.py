"""Conformance with the textbook: for each construct of AL that Gelfond and Kahl's
programs use (default negation, defaults with and without their CR rule,
per-instance exceptions, free names, anonymous variables), a textbook-style
program whose answers through alc are checked against the textbook's own ASP
encoding of it, written here by hand and solved directly with clingo.

An answer is that of `alc query`: `true` where the literal holds in every
(optimal) answer set, `false` where its complement does, `unknown` otherwise.
"""

from __future__ import annotations

import clingo
import pytest

from alc.diagnostics import Diagnostics
from alc.explain import explain, query
from alc.parse import parse_literal
from alc.pipeline import compile_files

from helpers import dedent, write


def alc_answers(tmp_path, domain: str, scenario: str, questions: dict[str, int | None]) -> dict[str, str]:
    """`alc query`'s answer to each literal (a fluent's at its step; `lit@N` asks
    for a fluent at step N as a second question)."""
    compiled = compile_files(write(tmp_path, "domain.al", dedent(domain)),
                             write(tmp_path, "scenario.al", dedent(scenario)))
    answers = {}
    for text, step in questions.items():
        literal = parse_literal(text.split("@")[0], "<query>", Diagnostics())
        answers[text] = query(compiled, literal, step).answer
    return answers


def textbook_answers(program: str, questions: dict[str, int | None]) -> dict[str, str]:
    """The same answers read off the optimal answer sets of a textbook program,
    where a fluent's literal at step I is holds(f, I) and its complement
    -holds(f, I), and a static's is the atom and its classical negation."""
    control = clingo.Control(["--models=0", "--opt-mode=optN", "--warn=none"])
    control.add("base", [], program)
    control.ground([("base", [])])
    models: list[set[str]] = []

    def on_model(model: clingo.Model) -> None:
        if model.optimality_proven or not model.cost:
            models.append({str(s) for s in model.symbols(atoms=True)})
    control.solve(on_model=on_model)
    assert models, "the textbook program has no answer set"
    answers = {}
    for text, step in questions.items():
        negated = text.startswith("-")
        atom = clingo.parse_term(text.split("@")[0].lstrip("-"))
        positive = str(atom) if step is None else f"holds({atom},{step})"
        holds = all(positive in m for m in models)
        against = all(f"-{positive}" in m for m in models)
        answer = "true" if holds else "false" if against else "unknown"
        if negated:
            answer = {"true": "false", "false": "true"}.get(answer, answer)
        answers[text] = answer
    return answers


def conforms(tmp_path, domain: str, scenario: str, textbook: str, questions: dict[str, int | None]) -> dict:
    ours = alc_answers(tmp_path, domain, scenario, questions)
    assert ours == textbook_answers(textbook, questions)
    return ours


# --- default negation ----------------------------------------------------------

NAF_DOMAIN = """
    sorts
      bird.
    objects
      tweety, sam, pingu : bird.
    statics
      penguin(bird).
      abnormal(bird).
      flies(bird).
      wounded(bird).
    fluents
      basic hungry(bird).
      defined restless(bird).
    laws
      penguin(pingu).
      -wounded(tweety).
      -wounded(pingu).
      abnormal(X) if penguin(X).
      abnormal(X) if not -wounded(X).
      flies(X) if bird(X), not abnormal(X).
      -flies(X) if penguin(X).
      restless(X) if not -hungry(X), not penguin(X).
"""

NAF_SCENARIO = """
    initially
      hungry(tweety).
      -hungry(sam).
      hungry(pingu).
"""

NAF_TEXTBOOK = """
    bird(tweety). bird(sam). bird(pingu).
    penguin(pingu).
    -wounded(tweety). -wounded(pingu).
    abnormal(X) :- penguin(X).
    abnormal(X) :- bird(X), not -wounded(X).
    flies(X) :- bird(X), not abnormal(X).
    -flies(X) :- penguin(X).
    holds(hungry(tweety), 0). -holds(hungry(sam), 0). holds(hungry(pingu), 0).
    holds(restless(X), 0) :- bird(X), not -holds(hungry(X), 0), not penguin(X).
    -holds(restless(X), 0) :- bird(X), not holds(restless(X), 0).
"""


def test_default_negation_conforms_to_the_textbook(tmp_path):
    questions = {"flies(tweety)": None, "flies(sam)": None, "flies(pingu)": None,
                 "abnormal(sam)": None, "restless(tweety)": 0, "restless(sam)": 0, "restless(pingu)": 0}
    answers = conforms(tmp_path, NAF_DOMAIN, NAF_SCENARIO, NAF_TEXTBOOK, questions)
    # `not` is certain where `unless` would leave the open static unknown
    assert answers["flies(tweety)"] == "true" and answers["flies(sam)"] == "unknown"
    assert answers["flies(pingu)"] == "false" and answers["restless(tweety)"] == "true"


def test_unless_is_weaker_than_not_on_an_open_static(tmp_path):
    """The issue's complaint, kept: `unless e` means `not -e`, so a default with
    `unless penguin(X)` says nothing of a bird not known to be no penguin (the
    static is open: a fact states its negation)."""
    domain = """
        sorts
          bird.
        objects
          tweety, pingu : bird.
        statics
          penguin(bird).
          flies(bird).
          flies_naf(bird).
        defaults
          flying: flies(X) if bird(X) unless penguin(X).
        laws
          -penguin(pingu).
          flies_naf(X) if bird(X), not penguin(X).
    """
    answers = alc_answers(tmp_path, domain, "", {"flies(tweety)": None, "flies_naf(tweety)": None})
    assert answers == {"flies(tweety)": "unknown", "flies_naf(tweety)": "true"}


# --- plain defaults ------------------------------------------------------------

TV_DOMAIN = """
    sorts
      device.
    objects
      tv, radio : device.
    statics
      broken(device).
    fluents
      basic on(device).
      defined shows(device).
    actions
      agent press(device).
    laws
      press(X) causes on(X).
      shows(X) if on(X), -broken(X).
      fix: broken(X) :+ device(X).
    defaults
      plain sound: -broken(X) if device(X).
"""

TV_SCENARIO = """
    initially
      -on(tv).
    history
      hpd(press(tv), 0).
      obs(shows(tv), false, 1).
"""

# Chapter 5's default with chapter 10's CR rule and the translation of AL of ch. 8:
# one explanation, fix(tv).
TV_TEXTBOOK = """
    device(tv). device(radio). step(0..1).
    -broken(X) :- device(X), not ab(sound(X)), not broken(X).
    { appl(fix(X)) } :- device(X).
    broken(X) :- appl(fix(X)).
    #minimize { 1, X : appl(fix(X)) }.
    holds(on(X), I+1) :- occurs(press(X), I), step(I+1).
    holds(shows(X), I) :- holds(on(X), I), -broken(X).
    -holds(shows(X), I) :- device(X), step(I), not holds(shows(X), I).
    holds(on(X), I+1) :- holds(on(X), I), not -holds(on(X), I+1), step(I+1).
    -holds(on(X), I+1) :- -holds(on(X), I), not holds(on(X), I+1), step(I+1).
    holds(on(X), 0) | -holds(on(X), 0) :- device(X).
    -holds(on(tv), 0).
    occurs(press(tv), 0).
    :- holds(shows(tv), 1).
"""


def test_a_plain_default_conforms_to_the_textbook(tmp_path):
    questions = {"broken(tv)": None, "broken(radio)": None, "shows(tv)": 1, "on(radio)": 1, "on(tv)": 1}
    answers = conforms(tmp_path, TV_DOMAIN, TV_SCENARIO, TV_TEXTBOOK, questions)
    assert answers["broken(tv)"] == "true" and answers["broken(radio)"] == "false"


def test_a_plain_default_is_never_part_of_an_explanation(tmp_path):
    """With its CR rule the default is a second explanation as cheap as `fix`
    (the issue's two answers where the textbook has one); plain, it is not."""
    def explanations(domain):
        folder = tmp_path / str(len(list(tmp_path.iterdir())))
        folder.mkdir()
        compiled = compile_files(write(folder, "tv.al", dedent(domain)),
                                 write(folder, "screen.al", dedent(TV_SCENARIO)))
        return [(e.assumptions, e.defaults) for e in explain(compiled).explanations]

    assert explanations(TV_DOMAIN) == [((("fix", "broken(tv)"),), ())]
    restorable = TV_DOMAIN.replace("plain sound", "sound")
    assert sorted(explanations(restorable)) == [((), (("sound", "broken(tv)"),)),
                                                ((("fix", "broken(tv)"),), ())]


# --- free names ----------------------------------------------------------------

# A block named `t`, a static named `ab`, a default named `ab` too, a fluent named
# `holds`, a defined fluent `occurs` and an action `step`: none of them a name of
# the compiler's, so all may be the user's.
FREE_DOMAIN = """
    sorts
      block.
    objects
      t, u : block.
    statics
      ab(block).
    fluents
      basic holds(block).
      defined occurs(block).
    actions
      agent step(block).
    laws
      ab(u).
      step(B) causes holds(B).
      occurs(B) if holds(B), not ab(B).
      impossible step(B) if ab(B).
    defaults
      plain ab: -ab(B) if block(B).
"""

FREE_SCENARIO = """
    initially
      -holds(t).
      -holds(u).
    history
      hpd(step(t), 0).
"""

FREE_TEXTBOOK = """
    block(t). block(u). step(0..1).
    ab(u).
    -ab(B) :- block(B), not ab(ab(B)), not ab(B).
    holds(holds(B), I+1) :- occurs(step(B), I), step(I+1).
    holds(occurs(B), I) :- holds(holds(B), I), not ab(B).
    -holds(occurs(B), I) :- block(B), step(I), not holds(occurs(B), I).
    :- occurs(step(B), I), ab(B).
    holds(holds(B), I+1) :- holds(holds(B), I), not -holds(holds(B), I+1), step(I+1).
    -holds(holds(B), I+1) :- -holds(holds(B), I), not holds(holds(B), I+1), step(I+1).
    -holds(holds(t), 0). -holds(holds(u), 0).
    occurs(step(t), 0).
"""


def test_free_names_conform_to_the_textbook(tmp_path):
    questions = {"holds(t)": 1, "holds(u)": 1, "occurs(t)": 1, "occurs(u)": 1, "ab(t)": None, "ab(u)": None}
    answers = conforms(tmp_path, FREE_DOMAIN, FREE_SCENARIO, FREE_TEXTBOOK, questions)
    assert answers == {"holds(t)": "true", "holds(u)": "false", "occurs(t)": "true", "occurs(u)": "false",
                       "ab(t)": "false", "ab(u)": "true"}


# --- anonymous variables -------------------------------------------------------

ANON_DOMAIN = """
    sorts
      thing.
      block, table :: thing.
    objects
      a, b, c : block.
      tab : table.
    fluents
      basic on(block, thing).
      defined covered(thing).
      defined placed(block).
    actions
      agent put(block, thing).
    laws
      put(B, L) causes on(B, L).
      -on(B, L2) if on(B, L1), L1 != L2.
      covered(X) if on(_, X).
      placed(B) if on(B, _).
      impossible put(B, _) if covered(B).
"""

ANON_SCENARIO = """
    initially
      on(a, tab).
      on(b, a).
      -on(c, tab).
      -on(c, a).
      -on(c, b).
      -on(c, c).
    history
      hpd(put(b, tab), 0).
"""

ANON_TEXTBOOK = """
    block(a;b;c). table(tab). thing(X) :- block(X). thing(X) :- table(X). step(0..1).
    holds(on(B, L), I+1) :- occurs(put(B, L), I), step(I+1).
    -holds(on(B, L2), I) :- holds(on(B, L1), I), thing(L2), L1 != L2.
    holds(covered(X), I) :- holds(on(Y, X), I).
    -holds(covered(X), I) :- thing(X), step(I), not holds(covered(X), I).
    holds(placed(B), I) :- holds(on(B, Y), I).
    -holds(placed(B), I) :- block(B), step(I), not holds(placed(B), I).
    :- occurs(put(B, L), I), holds(covered(B), I).
    holds(on(B, L), I+1) :- holds(on(B, L), I), not -holds(on(B, L), I+1), step(I+1).
    -holds(on(B, L), I+1) :- -holds(on(B, L), I), not holds(on(B, L), I+1), step(I+1).
    holds(on(B, L), 0) | -holds(on(B, L), 0) :- block(B), thing(L).
    holds(on(a, tab), 0). holds(on(b, a), 0).
    -holds(on(c, tab), 0). -holds(on(c, a), 0). -holds(on(c, b), 0). -holds(on(c, c), 0).
    occurs(put(b, tab), 0).
"""


def test_anonymous_variables_conform_to_the_textbook(tmp_path):
    questions = {"covered(a)": 0, "covered(a)@1": 1, "covered(tab)": 1, "placed(b)": 1, "placed(c)": 1,
                 "on(b, tab)": 1}
    answers = conforms(tmp_path, ANON_DOMAIN, ANON_SCENARIO, ANON_TEXTBOOK, questions)
    assert answers["covered(a)"] == "true" and answers["covered(a)@1"] == "false"
    assert answers["placed(c)"] == "false" and answers["covered(tab)"] == "true"


# --- per-instance exceptions -----------------------------------------------------

EXCEPT_DOMAIN = """
    sorts
      person.
    objects
      mary, john, ann : person.
    statics
      likes_tea(person).
      sick(person).
    laws
      sick(john).
    defaults
      plain tea: likes_tea(P) if person(P).
      except tea(mary).
      except tea(P) if sick(P).
"""

EXCEPT_TEXTBOOK = """
    person(mary; john; ann).
    sick(john).
    likes_tea(P) :- person(P), not ab(tea(P)), not -likes_tea(P).
    ab(tea(mary)).
    ab(tea(P)) :- sick(P).
"""


def test_per_instance_exceptions_conform_to_the_textbook(tmp_path):
    questions = {"likes_tea(mary)": None, "likes_tea(john)": None, "likes_tea(ann)": None}
    answers = conforms(tmp_path, EXCEPT_DOMAIN, "", EXCEPT_TEXTBOOK, questions)
    assert answers == {"likes_tea(mary)": "unknown", "likes_tea(john)": "unknown", "likes_tea(ann)": "true"}


def test_an_exception_in_a_scenario_blocks_a_domain_default(tmp_path):
    domain = EXCEPT_DOMAIN.replace("      except tea(mary).\n", "")
    answers = alc_answers(tmp_path, domain, "defaults\n  except tea(ann).\n",
                          {"likes_tea(mary)": None, "likes_tea(ann)": None})
    assert answers == {"likes_tea(mary)": "true", "likes_tea(ann)": "unknown"}


# --- terms with function symbols: a default named d(X) -----------------------------

NAMED_DOMAIN = """
    sorts
      person.
      dish.
    objects
      mary, ann : person.
      tea, soup : dish.
    statics
      likes(person, dish).
      polite(person).
    laws
      polite(mary).
      polite(ann).
    defaults
      plain d(D, P): likes(P, D) if polite(P), dish(D).
      except d(tea, mary).
      except d(_, ann) if -polite(mary).
"""

NAMED_TEXTBOOK = """
    person(mary; ann). dish(tea; soup).
    polite(mary). polite(ann).
    likes(P, D) :- polite(P), dish(D), not ab(d(D, P)), not -likes(P, D).
    ab(d(tea, mary)).
    ab(d(D, ann)) :- dish(D), -polite(mary).
"""


def test_a_default_named_over_its_variables_conforms_to_the_textbook(tmp_path):
    questions = {"likes(mary, tea)": None, "likes(mary, soup)": None, "likes(ann, tea)": None,
                 "likes(ann, soup)": None}
    answers = conforms(tmp_path, NAMED_DOMAIN, "", NAMED_TEXTBOOK, questions)
    assert answers == {"likes(mary, tea)": "unknown", "likes(mary, soup)": "true",
                       "likes(ann, tea)": "true", "likes(ann, soup)": "true"}
