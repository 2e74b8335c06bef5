"""Lowering choices that must not change the answer sets."""

import re
from pathlib import Path

import clingo
import pytest

from alc.emit import render_domain, render_scenario
from alc.errors import HistoryMismatch
from alc.explain import plan_scenario
from alc.lower import framing, lower_domain, lower_scenario
from alc.pipeline import compile_files
from alc.relevance import lower_relevance
from alc.solve import _PARSED, ClingoMessages, Mode, Session, SolveError, _load, _plan_of, plan

from bench.gen import domain as generated_domain
from helpers import SHIPPED, literals_naming_a_fluent

ROOT = Path(__file__).resolve().parent.parent
BLOCKS = ROOT / "domains" / "blocks"
RESTAURANT = ROOT / "domains" / "restaurant"


def answer_sets(programs, steps, parts=("step",), falsity=True):
    """Every (optimal) answer set of the history, as frozensets of holds/occurs
    atoms (without the -holds and -occurs atoms unless ``falsity``)."""
    control = clingo.Control(["--models=0", "--warn=none", "--opt-mode=optN"])
    for text in programs:
        control.add("base", [], text)
    control.ground([("base", [])])
    for t in range(steps + 1):
        control.ground([(part, [clingo.Number(t)]) for part in (*parts, "history", "interface") + ("initial",) * (t == 0)])
    found = set()

    def on_model(model):  # returning False would stop the search
        if model.optimality_proven or not model.cost:
            found.add(frozenset(str(a) for a in model.symbols(atoms=True)
                                if a.name in ("holds", "occurs") and (falsity or a.positive)))

    control.solve(on_model=on_model)
    return found


def encodings(domain, scenario):
    """The programs of a domain and scenario as alc lowers them (framed), with
    linear uniqueness only, and as the textbook does; and the compiled artifact."""
    compiled = compile_files(domain, scenario)
    linear = render_domain(compiled.model, lower_domain(compiled.model, framed=False))
    textbook = render_domain(compiled.model, lower_domain(compiled.model, linear_uniqueness=False, framed=False))
    return {"framed": [compiled.domain.text, compiled.scenario.text],
            "linear": [linear.text, compiled.scenario.text],
            "textbook": [textbook.text, compiled.scenario.text]}, compiled


def assert_same_answer_sets(programs, steps, parts=("step",)):
    """Linear uniqueness keeps the textbook's answer sets, atoms of falsity
    included; the framed program keeps what holds and occurs. The textbook's
    states are complete (every fluent holds or is false), so the two say the same."""
    expected = answer_sets(programs["textbook"], steps, parts)
    assert expected  # the comparison says something only if there are answer sets
    assert answer_sets(programs["linear"], steps, parts) == expected
    positive = {frozenset(a for a in answer if not a.startswith("-")) for answer in expected}
    assert answer_sets(programs["framed"], steps, parts, falsity=False) == positive
    return expected


def open_blocks(instance: str, tmp_path, history: str) -> Path:
    """A blocks instance with its table facts left out, so that the initial state
    is partly open and uniqueness has work to do."""
    source = (BLOCKS / f"{instance}.al").read_text(encoding="utf-8")
    source = source[:source.index("\ngoal")]
    lines = [l for l in source.splitlines() if not l.strip().startswith("on(") or "tab)" not in l]
    scenario = tmp_path / f"{instance}.al"
    scenario.write_text("\n".join(lines) + f"\n{history}", encoding="utf-8")
    return scenario


@pytest.mark.parametrize("instance", ["tower3", "sussman"])
def test_lowerings_keep_the_answer_sets_of_the_blocks_world(instance, tmp_path):
    top = {"tower3": "b1", "sussman": "c"}[instance]
    scenario = open_blocks(instance, tmp_path, f"history\n  hpd(put({top}, tab), 0).\n")
    programs, compiled = encodings(BLOCKS / "blocks.al", scenario)
    assert compiled.lowered_domain.framed and framing(compiled.model).keyed == {0, 1}  # both uniqueness laws
    assert_same_answer_sets(programs, 1)


def test_lowerings_keep_the_answer_sets_of_every_plan_of_three_steps(tmp_path):
    # Every sequence of three actions from a partly open tower3 (no goal: the agent
    # acts at every step).
    scenario = open_blocks("tower3", tmp_path, "")
    programs, _ = encodings(BLOCKS / "blocks.al", scenario)
    found = assert_same_answer_sets(programs, 3, ("step", "sequential"))
    assert len(found) > 20


def test_lowerings_keep_the_answer_sets_of_the_restaurant():
    programs, compiled = encodings(RESTAURANT / "restaurant.al", RESTAURANT / "locked_door.al")
    assert compiled.lowered_domain.framed
    found = assert_same_answer_sets(programs, 3, ("step", "diagnose", "cardinality"))
    assert len(found) > 1


@pytest.mark.parametrize("scenario", ["return_dish", "seat_guest", "fetch_dish", "dish_not_at_table",
                                      "locked_door"])
def test_lowerings_find_the_same_plans_in_the_restaurant(scenario):
    # Every shortest plan, as `alc plan --all` finds them (the open initial state
    # gives far too many answer sets to compare whole).
    programs, compiled = encodings(RESTAURANT / "restaurant.al", RESTAURANT / f"{scenario}.al")
    agents = compiled.model.signature.agent_actions()
    start = compiled.lowered_scenario.current_step
    mode = Mode(True, "cardinality", "minimal" if scenario == "locked_door" else None, True)
    found = {name: plan(texts, start, agents, 8, all_plans=True, mode=mode) for name, texts in programs.items()}
    assert found["textbook"].status == "found"
    for name in ("linear", "framed"):
        assert (found[name].length, found[name].plans) == (found["textbook"].length, found["textbook"].plans)


def waiting(program: str, agents: dict[str, int]) -> str:
    """The planning module as it was: the agent may wait, but not between actions."""
    assert program.count("\n1 { alc_occurs_") == 2  # the sequential and the concurrent choice
    acted = "".join(f"alc_acted(t-1) :- alc_occurs_{name}({''.join(f'X{i}, ' for i in range(arity))}t-1), t > 0.\n"
                    for name, arity in agents.items())
    return (program.replace("\n1 { alc_occurs_", "\n{ alc_occurs_") + "#program step(t).\n" + acted
            + ":- alc_now(N), t-2 >= N, alc_acted(t-1), not alc_acted(t-2).\n")


def planning(domain: Path, scenario: str, sequential: bool = True, semantics: str = "cardinality"):
    """A shipped scenario's compiled programs and what plan() needs for them, as
    `alc plan` plans it (locked_door's history needs an explanation)."""
    compiled = compile_files(domain / f"{domain.name}.al", domain / f"{scenario}.al")
    mode = Mode(sequential, semantics, "minimal" if scenario == "locked_door" else None, compiled.model.restoring)
    return (compiled.programs(), compiled.lowered_scenario.current_step,
            compiled.model.signature.agent_actions(), mode)


@pytest.mark.parametrize("sequential", [True, False], ids=["sequential", "concurrent"])
@pytest.mark.parametrize("domain,scenario", [
    (RESTAURANT, "return_dish"), (RESTAURANT, "seat_guest"), (RESTAURANT, "locked_door"),
    (BLOCKS, "sussman"), (BLOCKS, "tower5_reverse")])
def test_acting_at_every_step_finds_the_plans_that_waiting_would(domain, scenario, sequential):
    # The planner acts at every step until the goal holds; with waiting allowed
    # (and no gaps between actions) the shortest plans are the same, since a step
    # with no action leaves the state as it is.
    eager, start, agents, mode = planning(domain, scenario, sequential)
    found = [plan(texts, start, agents, 8, all_plans=True, mode=mode)
             for texts in (eager, [waiting(eager[0], agents), *eager[1:]])]
    assert found[0].status == "found" and found[0].plans
    assert (found[0].length, found[0].plans) == (found[1].length, found[1].plans)


@pytest.mark.parametrize("semantics", ["cardinality", "subset"])
@pytest.mark.parametrize("domain,scenario", [
    (RESTAURANT, "return_dish"), (RESTAURANT, "seat_guest_kitchen"), (RESTAURANT, "locked_door"),
    (BLOCKS, "sussman"), (BLOCKS, "tower7_build")])
def test_grounding_ahead_of_the_horizon_finds_the_plans_of_one_step_at_a_time(domain, scenario, semantics):
    # plan() grounds later steps than the horizon it solves for; the agent does
    # nothing once the goal holds, so every shortest plan is one found one step a
    # horizon, and the history is explained as cheaply (locked_door has two
    # minimal explanations: either may be reported). Also where there is no plan
    # of the allowed length.
    programs, start, agents, mode = planning(domain, scenario, semantics=semantics)
    ahead, step_by_step = (plan(programs, start, agents, 12, all_plans=True, mode=mode, ahead=a)
                           for a in (True, False))
    assert ahead.status == "found" and ahead.plans
    assert (ahead.length, ahead.plans, len(ahead.assumed)) == \
        (step_by_step.length, step_by_step.plans, len(step_by_step.assumed))
    short = [plan(programs, start, agents, ahead.length - 1, mode=mode, ahead=a) for a in (True, False)]
    assert [r.status for r in short] == ["no-plan", "no-plan"]


def test_a_dead_end_after_the_current_step_is_no_plan_not_an_inconsistent_history(tmp_path):
    # plan() grounds the first planned steps with the history and settles it with
    # their actions held back: here no action is ever executable, which would make
    # a settle that must act at those steps unsatisfiable.
    domain = tmp_path / "stuck.al"
    domain.write_text("fluents\n  basic done.\n  basic ready.\nactions\n  agent finish.\n"
                      "laws\n  finish causes done.\n  impossible finish if -ready.\n", encoding="utf-8")
    stuck, clash = tmp_path / "stuck_s.al", tmp_path / "clash_s.al"
    stuck.write_text("initially\n  -done. -ready.\ngoal\n  done.\n", encoding="utf-8")
    clash.write_text("initially\n  -done. -ready.\nhistory\n  obs(done, true, 0).\ngoal\n  done.\n",
                     encoding="utf-8")
    for scenario, status in ((stuck, "no-plan"), (clash, "inconsistent")):
        compiled = compile_files(domain, scenario)
        agents = compiled.model.signature.agent_actions()
        for ahead in (True, False):
            assert plan(compiled.programs(), 0, agents, 4, ahead=ahead).status == status, (scenario.name, ahead)
    # With a CR rule the history is settled by optimising (cardinality) or by a
    # probe of its own (subset), which must hold the actions back too.
    restoring = tmp_path / "stuck_cr.al"
    restoring.write_text(domain.read_text(encoding="utf-8").replace("fluents", "statics\n  s.\nfluents")
                         + "  r1: s :+ .\n", encoding="utf-8")
    compiled = compile_files(restoring, stuck)
    assert compiled.model.restoring
    for semantics in ("cardinality", "subset"):
        mode = Mode(True, semantics, None, True)
        found = plan(compiled.programs(), 0, compiled.model.signature.agent_actions(), 4, mode=mode)
        assert found.status == "no-plan", semantics


def test_a_history_at_its_first_step_is_inconsistent_or_explained_as_before(tmp_path):
    # plan() assumes no exogenous action where the history has no step before the
    # start: an observation at step 0 against the initial state is inconsistent;
    # a history of three steps is still explained by the door locked.
    text = (RESTAURANT / "return_dish.al").read_text(encoding="utf-8")
    clash = tmp_path / "clash.al"
    clash.write_text(text.replace("goal", "history\n  obs(has_location(rob1, a1), false, 0).\ngoal"),
                     encoding="utf-8")
    compiled = compile_files(RESTAURANT / "restaurant.al", clash)
    assert plan_scenario(compiled, 6).status == "inconsistent"
    locked = plan_scenario(compile_files(RESTAURANT / "restaurant.al", RESTAURANT / "locked_door.al"), 8)
    assert locked.status == "found" and locked.assumed


def test_a_plan_keeps_to_the_cr_rules_the_history_needs(tmp_path):
    # The observation of g needs r1; going needs r2 in one domain (a second
    # application: no plan) and r1 in the other (the history's own: a plan).
    laws = ("statics\n  s. u.\nfluents\n  basic done.\n  defined g.\nactions\n  agent go.\n"
            "laws\n  go causes done.\n  g if s.\n  impossible go if -{}.\n  r1: s :+ .\n  r2: u :+ .\n")
    observed, unobserved = tmp_path / "observed.al", tmp_path / "unobserved.al"
    observed.write_text("initially\n  -done.\nhistory\n  obs(g, true, 0).\ngoal\n  done.\n", encoding="utf-8")
    unobserved.write_text("initially\n  -done.\ngoal\n  done.\n", encoding="utf-8")
    for needs, scenario, status in (("u", observed, "no-plan"), ("s", observed, "found"),
                                    ("s", unobserved, "no-plan")):
        domain = tmp_path / f"needs_{needs}.al"
        domain.write_text(laws.format(needs), encoding="utf-8")
        compiled = compile_files(domain, scenario)
        for semantics in ("cardinality", "subset"):
            found = plan(compiled.programs(), 0, compiled.model.signature.agent_actions(), 3,
                         all_plans=True, mode=Mode(True, semantics, None, True))
            assert found.status == status, (needs, scenario.name, semantics)
            if status == "found":
                assert [[s.actions for s in p] for p in found.plans] == [[("go",)]]


def test_every_plan_under_subset_minimal_explanations_is_listed():
    # Once the history's explanation is settled, enumerating by domRec would give
    # one model per set of CR rule applications: --all would list one plan.
    programs, start, agents, _ = planning(RESTAURANT, "locked_door", sequential=False)
    found = {semantics: plan(programs, start, agents, 6, all_plans=True, sequential=False,
                             mode=Mode(False, semantics, "minimal", True))
             for semantics in ("cardinality", "subset")}
    assert len(found["cardinality"].plans) > 1
    assert (found["subset"].length, found["subset"].plans) == (found["cardinality"].length,
                                                             found["cardinality"].plans)


def test_a_keyed_law_with_sorts_of_its_own_keeps_the_answer_sets(tmp_path):
    # Uniqueness among places only (rooms have their own law): the values'
    # sort literals narrow the values, not the keys.
    domain = tmp_path / "rooms.al"
    domain.write_text(
        "sorts\n  location.\n  place, room :: location.\n  thing.\n"
        "objects\n  p1, p2, p3 : place.\n  r1, r2 : room.\n  x, y : thing.\n"
        "fluents\n  basic at(thing, location).\n"
        "actions\n  agent go(thing, place).\n  agent enter(thing, room).\n"
        "laws\n  go(T, P) causes at(T, P).\n  enter(T, R) causes at(T, R).\n"
        "  -at(T, P2) if at(T, P1), place(P1), place(P2), P1 != P2.\n"
        "  -at(T, R2) if at(T, R1), room(R1), room(R2), R1 != R2.\n"
        "  impossible go(T, P) if at(T, P).\n", encoding="utf-8")
    scenario = tmp_path / "s.al"
    scenario.write_text("initially\n  at(x, p1). at(x, r1). -at(y, p3).\n"
                        "history\n  hpd(go(x, p2), 0).\n  hpd(enter(y, r2), 1).\n", encoding="utf-8")
    programs, compiled = encodings(domain, scenario)
    assert framing(compiled.model).keyed == {0, 1}
    found = assert_same_answer_sets(programs, 2)
    assert len(found) > 1


@pytest.mark.parametrize("initially", ["at(r, home).", ""])
def test_a_default_on_a_keyed_fluent_still_makes_its_other_values_false_at_step_0(tmp_path, initially):
    # The value at(r, hall) is left to a CR rule, so awareness gives it nothing;
    # at(r, home) holds (observed, or by default), so the uniqueness law makes
    # at(r, hall) false, and the default d, which reads -at(r, hall), holds: one
    # answer set, as in the textbook lowering. The framed program, whose keyed law
    # is a count, derived no falsity there, and left happy open.
    domain = tmp_path / "keyed.al"
    domain.write_text(
        "sorts\n  robot. place.\nobjects\n  r : robot.\n  home, hall : place.\n"
        "fluents\n  basic at(robot, place).\n  basic happy.\nactions\n  agent go(robot, place).\n"
        "laws\n  go(R, P) causes at(R, P).\n  -at(R, P2) if at(R, P1), P1 != P2.\n"
        "  r1: initially at(R, hall) :+ robot(R).\n"
        "defaults\n  d: initially happy if -at(r, hall).\n  h: initially at(R, home) if robot(R).\n",
        encoding="utf-8")
    scenario = tmp_path / "s.al"
    scenario.write_text(f"initially\n  {initially}\n", encoding="utf-8")
    programs, compiled = encodings(domain, scenario)
    assert framing(compiled.model).keyed == {0}
    found = assert_same_answer_sets(programs, 1, parts=("step", "cardinality"))
    assert len(found) == 1 and all("holds(happy,0)" in answer for answer in found)


def test_an_exception_that_reads_a_keyed_fluent_at_step_0_sees_its_other_values_false(tmp_path):
    # at(b, p2) is known, so the keyed law makes at(b, p1) false; settling it would
    # leave no atom of that falsity, which the exception to the initial default
    # reads: d must be blocked, and lit(b) left open, as in the textbook lowering.
    domain = tmp_path / "lamp.al"
    domain.write_text(
        "sorts\n  thing.\n  place.\nobjects\n  b : thing.\n  p1, p2 : place.\n"
        "fluents\n  basic at(thing, place).\n  basic lit(thing).\nactions\n  agent go(thing, place).\n"
        "laws\n  go(T, P) causes at(T, P).\n  -at(T, P2) if at(T, P1), P1 != P2.\n"
        "defaults\n  d: initially lit(X) if thing(X).\n  except d(X) if -at(X, p1).\n", encoding="utf-8")
    scenario = tmp_path / "s.al"
    scenario.write_text("initially\n  at(b, p2).\n", encoding="utf-8")
    programs, compiled = encodings(domain, scenario)
    assert "alc_settled_" not in compiled.domain.text
    found = assert_same_answer_sets(programs, 1, parts=("step", "cardinality"))
    assert len(found) == 2


def test_a_falsity_that_could_support_itself_keeps_the_textbook_lowering(tmp_path):
    # Read as absence, -f and -g would support each other: a new answer set in
    # which both turn false at step 1 with nothing to cause it.
    domain = tmp_path / "loop.al"
    domain.write_text("fluents\n  basic f.\n  basic g.\nactions\n  agent a.\n"
                      "laws\n  a causes f.\n  -f if -g.\n  -g if -f.\n", encoding="utf-8")
    scenario = tmp_path / "s.al"
    scenario.write_text("initially\n  f. g.\n", encoding="utf-8")
    programs, compiled = encodings(domain, scenario)
    assert framing(compiled.model) is None and not compiled.lowered_domain.framed
    assert answer_sets(programs["framed"], 1) == {frozenset({"holds(f,0)", "holds(g,0)", "holds(f,1)",
                                                              "holds(g,1)", "-occurs(a,0)"})}


def test_a_uniqueness_law_whose_values_follow_from_the_fluent_is_not_keyed():
    # has_location(Th, L2) if has_location(Th, L1), belongs(L1, L2): whether a room
    # is caused depends on the place, so the room's inertia cannot wait for it.
    compiled = compile_files(RESTAURANT / "restaurant.al")
    keyed = {compiled.model.constraints[n].node.head.atom.name for n in framing(compiled.model).keyed}
    assert keyed == {"in_hand"}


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
    assert "holds(f(X), alc_t) :- not holds(d(X), alc_t), thing(X)." in compiled.domain.text
    found = {frozenset(a for a in answer if not a.startswith("-"))
             for answer in answer_sets([compiled.domain.text, compiled.scenario.text], 1)}
    assert found == {frozenset({"holds(g(b),0)", "holds(d(b),0)", "holds(f(a),0)",
                                "occurs(act(a),0)", "holds(g(a),1)", "holds(g(b),1)",
                                "holds(d(a),1)", "holds(d(b),1)"})}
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


# --- a predicate per fluent and action (alc.lower.Vocabulary) -----------------------

# The parts grounded at each step: the history with planning one action at a time,
# any set of actions at once, minimal explanations, every explanation.
MODES = [("step", "sequential", "cardinality"), ("step", "concurrent", "cardinality"),
         ("step", "diagnose", "cardinality"), ("step", "diagnose_all", "cardinality")]
# More optimal answer sets than this (an initial state left open: millions of
# states) are compared by their brave and cautious consequences instead.
LIMIT = 5_000


def both_vocabularies(domain, scenario, framed: bool = False):
    """The programs with a predicate per fluent and action (framed as compiled,
    or not), and the same lowered over holds/2 and occurs/2 as before there was
    a predicate per fluent and action; and the current step."""
    compiled = compile_files(domain, scenario)
    model = compiled.model
    reference = lower_domain(model, indexed=False)
    old = [render_domain(model, reference, lower_relevance(model)).text]
    new = compiled.programs() if framed else \
        [render_domain(model, lower_domain(model, framed=False), lower_relevance(model)).text]
    if scenario is not None:
        old.append(render_scenario(model, lower_scenario(model, indexed=False)).text)
        if not framed:
            new.append(compiled.scenario.text)
    now = compiled.lowered_scenario.current_step if compiled.lowered_scenario else 0
    return new, old, now


def grounded(programs, steps, parts, enum_mode="auto", at_once=True) -> clingo.Control:
    """The programs with base and the parts at steps 0..steps grounded in one call,
    as alc.solve.Session grows a history, or one call a step (``at_once`` False),
    as runtime.transition does."""
    control = clingo.Control(["--models=0", "--warn=none", "--opt-mode=optN", f"--enum-mode={enum_mode}"])
    for text in programs:
        control.add("base", [], text)
    control.ground([("base", [])])
    calls = [[(part, [clingo.Number(t)]) for part in (*parts, "history", "interface") + ("initial",) * (t == 0)]
             for t in range(steps + 1)]
    for call in ([sum(calls, [])] if at_once else calls):
        control.ground(call)
    return control


def optimal(control: clingo.Control, limit: int | None = None, falsity: bool = True) -> list[frozenset[str]]:
    """The optimal answer sets (with enum_mode brave or cautious, the last is the
    consequences), as frozensets of holds, -holds, occurs and -occurs atoms (only
    holds and occurs unless ``falsity``); with ``limit``, only whether there are
    more than that many (a list of empty sets)."""
    found = []

    def on_model(model):
        if model.optimality_proven or not model.cost:
            found.append(frozenset() if limit else
                         frozenset(str(a) for a in model.symbols(atoms=True)
                                   if a.name in ("holds", "occurs") and (falsity or a.positive)))
        return not limit or len(found) <= limit

    control.solve(on_model=on_model)
    return found


def pair_id(pair) -> str:
    domain, scenario = pair
    return f"{domain.stem}+{scenario.stem}" if scenario else domain.stem


def assert_same_in_every_mode(indexed, reference, steps, falsity: bool = True):
    """The same answer sets, in every mode; grounded step by step too (without
    ``falsity``, as a framed program is compared: what holds and occurs). (The
    reference grounded step by step is not a reference: clingo 5.8 then admits,
    on restaurant+fetch_dish, a model with both holds(in_hand(rob1,t1),1) and its
    complement.)"""
    for parts in MODES:
        if len(optimal(grounded(reference, steps, parts), LIMIT)) <= LIMIT:
            expected = set(optimal(grounded(reference, steps, parts), falsity=falsity))
            assert set(optimal(grounded(indexed, steps, parts), falsity=falsity)) == expected, parts
            assert set(optimal(grounded(indexed, steps, parts, at_once=False), falsity=falsity)) == expected, parts
            continue
        for enum_mode in ("brave", "cautious"):
            consequences = [optimal(grounded(programs, steps, parts, enum_mode), falsity=falsity)[-1]
                            for programs in (indexed, reference)]
            assert consequences[0] == consequences[1], (parts, enum_mode)


@pytest.mark.parametrize("pair", SHIPPED, ids=pair_id)
def test_a_predicate_per_fluent_and_action_keeps_the_answer_sets(pair):
    # The history and one step beyond it, in every mode the solver grounds.
    indexed, reference, now = both_vocabularies(*pair)
    assert_same_in_every_mode(indexed, reference, now + 1)


@pytest.mark.parametrize("pair", SHIPPED, ids=pair_id)
def test_the_compiled_program_keeps_what_holds_and_occurs(pair):
    # Framed as compiled: falsity is absence after step 0.
    compiled, reference, now = both_vocabularies(*pair, framed=True)
    assert_same_in_every_mode(compiled, reference, now + 1, falsity=False)


@pytest.mark.parametrize("instance", ["tower3", "sussman"])
def test_a_predicate_per_fluent_and_action_keeps_an_open_initial_state(instance, tmp_path):
    indexed, reference, now = both_vocabularies(BLOCKS / "blocks.al", open_instance(instance, tmp_path))
    assert_same_in_every_mode(indexed, reference, 2)


def test_no_rule_names_a_fluent_or_action_inside_the_interface(tmp_path):
    # What keeps grounding linear in the number of laws: the laws and the axioms
    # per fluent and action read their own predicates, never holds(f(..), t).
    generated = tmp_path / "generated.al"
    generated.write_text(generated_domain(100), encoding="utf-8")
    for domain, scenario in SHIPPED + [(generated, None)]:
        indexed, reference, _ = both_vocabularies(domain, scenario)
        assert literals_naming_a_fluent("\n".join(indexed)) == [], pair_id((domain, scenario))
    assert literals_naming_a_fluent("\n".join(reference))  # the check finds them where they are


def test_planning_from_an_earlier_step_than_the_history_reaches_is_refused():
    # plan() settles the history, and grounds its records, up to the step it plans
    # from; dish_not_at_table's history runs to step 1.
    programs, now, agents, mode = planning(RESTAURANT, "dish_not_at_table")
    assert now == 1 and plan(programs, now, agents, 10, mode=mode).status == "found"
    with pytest.raises(HistoryMismatch, match="the history runs to step 1"):
        plan(programs, 0, agents, 10, mode=mode)
    with pytest.raises(HistoryMismatch, match="the history ends at step 1"):
        plan(programs, 2, agents, 10, mode=mode)


@pytest.mark.parametrize("scenario", ["locked_door", "return_dish"])
def test_the_history_is_explained_in_the_session_that_tried_it_as_recorded(scenario):
    # plan_scenario solves the history as recorded, and lets the diagnosis in (an
    # external) only where that fails; the plans are those of a session that
    # explains the history from the start, or of one that never does.
    from alc.explain import plan_scenario

    compiled = compile_files(RESTAURANT / "restaurant.al", RESTAURANT / f"{scenario}.al")
    programs, start, agents, mode = planning(RESTAURANT, scenario)
    found = plan_scenario(compiled, 8, all_plans=True)
    expected = plan(programs, start, agents, 8, all_plans=True, mode=mode)
    assert found.status == expected.status == "found"
    assert (found.length, found.plans, len(found.assumed)) == \
        (expected.length, expected.plans, len(expected.assumed))
    assert bool(found.assumed) == (scenario == "locked_door")


def test_a_plan_is_read_off_the_actions_predicates_or_occurs():
    # alc's own predicates, with and without arguments, and a textbook program's
    # occurs/2; what is not an agent action, is negated or before the start is not
    # part of the plan.
    atoms = ["alc_occurs_put(b1,tab,2)", "alc_occurs_wait(3)", "occurs(move(r,\"a,b\"),1)",
             "-alc_occurs_put(b2,tab,2)", "alc_occurs_lock(d,2)", "alc_occurs_put(b3,b1,0)",
             "occurs(1,2)", "expl(lock(d),1)"]
    found = _plan_of([clingo.parse_term(a) for a in atoms], 1, {"put": 2, "wait": 0, "move": 2})
    assert [(s.step, s.actions) for s in found] == [
        (1, ('move(r,"a,b")',)), (2, ("put(b1,tab)",)), (3, ("wait",))]


def test_a_program_given_again_is_added_as_the_statements_clingo_parsed():
    # The first time as text, the second time parsed and kept, then as kept: the
    # same answer sets each time, with parts and externals; an error stays one.
    text = ("#program base.\n{ a; b }.\n#external e.\nc :- a, e.\n"
            "#program step(t).\nd(t) :- b.\n#show a/0. #show c/0. #show d/1.\n")
    found = []
    for _ in range(3):
        control = clingo.Control(["0"])
        _load(control, text, ClingoMessages())
        control.ground([("base", []), ("step", [clingo.Number(1)])])
        control.assign_external(clingo.Function("e"), True)
        models = []
        control.solve(on_model=lambda m: models.append(sorted(map(str, m.symbols(shown=True)))))
        found.append(sorted(models))
    assert text in _PARSED
    assert found[0] == found[1] == found[2] == [[], ["a", "c"], ["a", "c", "d(1)"], ["d(1)"]]
    messages = []
    for _ in range(3):
        with pytest.raises(SolveError) as failure:
            Session(["a :- b(."])
        messages.append(failure.value.messages)
    assert messages[0] == messages[1] == messages[2] and messages[0][0].startswith("<block>:1:")


class _Received(clingo.Observer):
    """Counts the ground statements clingo receives (an external declared
    again, such as `alc_as_recorded` in each step's diagnosis part, is none).
    A rule whose head is an auxiliary atom of gringo's (no symbol: ``named`` tells)
    is counted by ``named_rules`` only where ``aux`` is true: gringo gives such
    rules again at every ground call for the projection of a variable written `_`,
    whatever the parts."""

    def __init__(self):
        self.count = 0
        self.externals: set[int] = set()
        self.heads: list[list[int]] = []

    def rule(self, choice, head, body):
        self.count += 1
        self.heads.append(list(head))

    def named_rules(self, named: set[int]) -> int:
        """The rules received whose head is empty or names an atom with a symbol."""
        return sum(1 for head in self.heads if not head or any(atom in named for atom in head))

    def weight_rule(self, choice, head, lower_bound, body):
        self.count += 1

    def minimize(self, priority, literals):
        self.count += len(literals)

    def heuristic(self, atom, type_, bias, priority, condition):
        self.count += 1

    def external(self, atom, value):
        self.count += atom not in self.externals
        self.externals.add(atom)


@pytest.mark.parametrize("domain,scenario", [pair for pair in SHIPPED if pair[1] is not None],
                         ids=lambda p: p.stem if isinstance(p, Path) else None)
def test_the_parts_about_the_past_ground_nothing_after_the_current_step(domain, scenario):
    # A planner grounds history(t), the diagnosis and the CR-rule parts only up
    # to the current step (Mode.records): every application of a CR rule, default
    # or assumed exogenous action is in base, at step 0 or before the current step.
    compiled = compile_files(domain, scenario)
    now = compiled.lowered_scenario.current_step
    every = [("diagnose", "cardinality"), ("diagnose_all", "subset")]
    for parts in every:
        received = _Received()
        control = clingo.Control(["--warn=none"])
        control.register_observer(received)
        for text in compiled.programs():
            control.add("base", [], text)
        steps = [(name, [clingo.Number(t)]) for t in range(now + 1)
                 for name in ("step", "history", "sequential", "check") + parts + ("initial",) * (t == 0)]
        control.ground([("base", [])] + steps)
        before, received.heads = received.count, []
        control.ground([(name, [clingo.Number(t)]) for t in range(now + 1, now + 4) for name in parts])
        named = {a.literal for a in control.symbolic_atoms}
        rules = len(received.heads)
        assert received.count - rules + received.named_rules(named) == before, parts
    names = [[name for name, _ in Mode(diagnosis=d, restoring=r, records=now).parts(now + 1)]
             for d, r in (("minimal", True), ("all", True), (None, False))]
    assert names[0] == names[1] == names[2] == ["step", "sequential", "check", "interface"]


NEVER_DOMAIN = """\
sorts
  robot. place.
objects
  r : robot.
  home, hall, vault, pit : place.
statics
  forbidden(place). joined(place, place).
fluents
  basic at(robot, place).
  basic rang.
actions
  agent go(robot, place).
  agent ring.
  agent jump(place, place).
laws
  forbidden(vault).
  joined(home, hall). joined(hall, vault). joined(hall, pit).
  joined(X, Y) if joined(Y, X).
  go(R, P) causes at(R, P).
  jump(P, Q) causes at(r, Q).
  ring causes rang.
  -at(R, P2) if at(R, P1), P1 != P2.
  impossible go(R, P) if forbidden(P).
  impossible go(R, P) if at(R, P).
  impossible jump(P, P).
  impossible jump(P, Q) if -joined(P, Q).
  impossible jump(P, Q) if at(r, X), X != P.
  impossible ring if joined(home, vault).
  impossible go(R, pit).
"""


@pytest.mark.parametrize("sequential", [True, False], ids=["sequential", "concurrent"])
def test_actions_no_state_makes_executable_are_left_out_of_the_planning_choice(tmp_path, sequential):
    # Executability conditions over statics and comparisons alone (alc_never_a)
    # prune the planning choice: every shortest plan is the one found with the
    # whole choice; a history that says such an action happened is still
    # inconsistent (the constraint stays).
    domain = tmp_path / "never.al"
    domain.write_text(NEVER_DOMAIN, encoding="utf-8")
    goals = {"far": "at(r, vault), rang", "hop": "at(r, pit)", "near": "at(r, hall), rang"}
    program = None
    for name, goal in goals.items():
        scenario = tmp_path / f"{name}.al"
        scenario.write_text(f"initially\n  at(r, home). -rang.\ngoal\n  {goal}.\n", encoding="utf-8")
        compiled = compile_files(domain, scenario)
        program = compiled.programs()[0]
        # every element's condition gone: `..., not alc_never_a(X..);` or `... }`
        whole = re.sub(r", not alc_never_\w+(\([^()]*\))?(?=;| \})", "", program)
        assert "alc_never_go(R, P) :- " in program and ", not alc_never_" not in whole
        agents = compiled.model.signature.agent_actions()
        mode = Mode(sequential, "cardinality", None, compiled.model.restoring)
        pruned, full = (plan([text, compiled.programs()[1]], 0, agents, 6, all_plans=True, mode=mode)
                        for text in (program, whole))
        assert pruned.status == full.status == "found", name
        assert (pruned.length, pruned.plans) == (full.length, full.plans), name
    assert "alc_never_ring :- joined(home, vault)." in program
    assert "alc_never_jump(P, P) :- place(P)." in program
    happened = tmp_path / "happened.al"
    happened.write_text("initially\n  at(r, home). -rang.\nhistory\n  hpd(jump(home, home), 0).\n"
                        "goal\n  rang.\n", encoding="utf-8")
    compiled = compile_files(domain, happened)
    assert plan(compiled.programs(), 1, compiled.model.signature.agent_actions(), 3).status == "inconsistent"


def test_a_precondition_whose_fluent_narrows_the_actions_sorts_stays_out_of_the_planning_choice(tmp_path):
    # `impossible go(R, P) if -open(P).` with open over rooms holds only of rooms:
    # going to the hall, which is no room, stays executable, so the planning choice
    # may not ask that open(hall) hold (no atom of it exists). The office example
    # of docs/language.md, reduced.
    domain = tmp_path / "doors.al"
    domain.write_text("sorts\n  place.\n  room, corridor :: place.\n  robot.\nobjects\n  rob : robot.\n"
                      "  office : room.\n  hall : corridor.\nfluents\n  basic at(robot, place).\n"
                      "  basic open(room).\nactions\n  agent go(robot, place).\n  agent unlatch(room).\n"
                      "laws\n  go(R, P) causes at(R, P).\n  unlatch(M) causes open(M).\n"
                      "  -at(R, P2) if at(R, P1), P1 != P2.\n  impossible go(R, P) if at(R, P).\n"
                      "  impossible go(R, M) if -open(M).\n", encoding="utf-8")
    scenario = tmp_path / "out.al"
    scenario.write_text("initially\n  at(rob, office). -open(office).\ngoal\n  at(rob, hall).\n", encoding="utf-8")
    compiled = compile_files(domain, scenario)
    program = compiled.programs()[0]
    assert "alc_holds_open(X2" not in program
    found = plan(compiled.programs(), 0, compiled.model.signature.agent_actions(), 3)
    assert found.status == "found" and found.length == 1
