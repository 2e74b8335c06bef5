"""Planning and diagnosis from a history, for the CLI and the runtime alike.

A ``Problem`` is what both need to know of a compiled domain and its history: the
program texts, the current step, the agent actions, whether the domain has
exogenous actions (so that a history can be explained) and whether it has CR rules
or defaults (so that it is optimised). ``alc plan`` and ``alc explain`` build it
from the compiler's output (alc.explain); the runtime builds it from the artifact
and the history it has recorded (alc.runtime.agent). There is one planner and one
diagnoser, here, over alc.solve; nothing in this module reads the compiler's AST.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Mapping

import clingo

from alc.names import APPLICATION, EXOGENOUS_APPLICATION, STEP
from alc.solve import (CARDINALITY, EVERY, MINIMAL, PROJECT_APPLICATIONS, SUBSET, Mode, PlanResult, Session,
                       Timing, plan)

PROJECTION = (PROJECT_APPLICATIONS + f"#program step({STEP}).\n"
              f"#project expl(A, {STEP}-1) : expl(A, {STEP}-1), {STEP} > 0.\n")


@dataclass(frozen=True)
class Problem:
    """A compiled domain with a history: what planning and diagnosis read."""

    programs: tuple[str, ...]
    now: int
    agent_actions: Mapping[str, int] = field(default_factory=lambda: MappingProxyType({}))
    exogenous: bool = False
    restoring: bool = False


def plan_problem(problem: Problem, max_steps: int, all_plans: bool = False, sequential: bool = True,
                 semantics: str = CARDINALITY, deadline: float | None = None) -> PlanResult:
    """Shortest plans from the history's current step, as `alc plan` finds them:
    with the history as recorded, or, if it is inconsistent, explained by a minimal
    set of exogenous actions (in a second session, grounded only then). Status "inconsistent" if even
    that fails, or if the domain has no exogenous action to explain it with."""
    mode = Mode(sequential, semantics, None, problem.restoring)
    return plan(list(problem.programs), problem.now, problem.agent_actions, max_steps, all_plans, mode=mode,
                fallback=MINIMAL if problem.exogenous else None, deadline=deadline)


def history_session(problem: Problem, semantics: str = CARDINALITY, horizon: int | None = None,
                    extra: str = "", fallback: str = MINIMAL, timing: Timing | None = None,
                    interface: bool = True, beyond_applications: bool = False,
                    deadline: float | None = None) -> tuple[Session, list] | None:
    """The history's answer sets, as recorded if it is consistent, else explained
    by exogenous actions (``fallback``: a minimal set, or every set; in the same
    session, ``Session.explaining`` then true): the session grown to ``horizon``
    (the current step by default) and its (projected, with ``extra``) models.
    None if neither has one. The time is added to ``timing``. ``interface``: whether
    holds/2 and occurs/2 are derived (readers of the fluents need them; explain
    reads ``expl`` and ``alc_appl`` only). ``beyond_applications``: the models
    projected onto ``extra`` may differ where their CR rule applications do not
    (a literal's value, exogenous actions chosen freely), which under the subset
    semantics needs the minimal sets fixed first."""
    mode = Mode(True, semantics, fallback if problem.exogenous else None, problem.restoring,
                interface=interface)
    session = Session(list(problem.programs), mode, every_model=bool(extra), extra=extra, project=bool(extra),
                      only_mode=True, deadline=deadline)
    session.as_recorded = problem.exogenous
    session.grow(max(problem.now, horizon or 0))
    attempt = session.models
    if extra and semantics == SUBSET and beyond_applications:
        # clingo's domRec enumeration gives one answer set per subset-minimal set of
        # CR rule applications: others with the same set (another explanation,
        # another value of the literal asked about) would be lost. The minimal sets
        # are found first (Session.settle), and every answer set of one is listed.
        # (Minimal explanations are CR rule applications themselves: nothing to lose.)
        attempt = lambda: session.models() if session.settle() else []
    models = session.as_recorded_first(attempt)
    if timing is not None:
        timing.add(session.timing)
    return (session, models) if models else None


def _settled(problem: Problem, semantics: str, deadline: float | None) -> Session | None:
    """A session of the history as recorded, grown to the current step and settled
    as ``plan`` settles it (None if the history has no answer set), every later
    step's records ground as they come."""
    mode = Mode(True, semantics, None, problem.restoring, interface=False, records=None)
    session = Session(list(problem.programs), mode, only_mode=True, deadline=deadline)
    session.grow(problem.now)
    return session if session.settle() else None


def follows(problem: Problem, actions: list[str], semantics: str = CARDINALITY,
            deadline: float | None = None) -> bool:
    """Whether ``actions``, one a step from the current one, still reach the goal
    from the history as recorded (not explained: a history that needs an
    explanation is for the planner to explain). The history is settled first, as
    ``plan`` settles it (the CR rules and defaults as cheap as they can be), then
    the actions must happen and the goal hold after the last."""
    end = problem.now + len(actions)
    session = _settled(problem, semantics, deadline)
    if session is None:
        return False
    facts = "".join(f"hpd({action},{problem.now + i}).\n" for i, action in enumerate(actions))
    session.add_part("alc_follows", facts)
    session.grow(end)
    return bool(session.models(query=end))


def certain(problem: Problem, semantics: str = CARDINALITY, deadline: float | None = None) -> bool:
    """Whether the goal holds at the current step in every answer set of the history
    (settled as ``plan`` settles it): a shortest plan of no steps says only that it
    holds in some."""
    session = _settled(problem, semantics, deadline)
    if session is None:
        return False
    session.add_part("alc_doubt", f":- goal({problem.now}).\n")
    return not session.models()


# A program that rules out the answer sets in which the goal holds now: a plan
# from what the history leaves possible but not certain.
DOUBT = f"#program step({STEP}).\n:- goal({STEP}), alc_now({STEP}).\n"


@dataclass(frozen=True)
class Diagnosis:
    """The answer sets of a history that explain it: ``explaining`` is true when
    exogenous actions had to be assumed (the history as recorded has no answer
    set); each model is given as its unrecorded exogenous actions and its CR rule
    and default applications, as ground terms."""

    explaining: bool
    models: tuple[tuple[tuple[tuple[str, int], ...], tuple[clingo.Symbol, ...]], ...]


def diagnose(problem: Problem, every: bool = False, semantics: str = CARDINALITY, timing: Timing | None = None,
             deadline: float | None = None) -> Diagnosis | None:
    """Minimal (or, with ``every``, all) explanations of the history: None if not
    even exogenous actions explain it."""
    found = history_session(problem, semantics, extra=PROJECTION, fallback=EVERY if every else MINIMAL,
                            timing=timing, interface=False, beyond_applications=every, deadline=deadline)
    if found is None:
        return None
    session, models = found
    read = []
    for atoms in models:
        exogenous = sorted(((str(a.arguments[0]), a.arguments[1].number) for a in atoms
                            if a.name == "expl" and len(a.arguments) == 2), key=lambda e: (e[1], e[0]))
        applied = tuple(sorted((a.arguments[0] for a in atoms if a.name == APPLICATION and a.arguments
                                and a.arguments[0].name != EXOGENOUS_APPLICATION), key=str))
        read.append((tuple(exogenous), applied))
    return Diagnosis(session.explaining, tuple(dict.fromkeys(read)))
