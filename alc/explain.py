"""Reasoning with histories: explanations of the unexpected, and queries.

An explanation is what restores the consistency of the history: exogenous actions
that happened unrecorded (`expl(A, I)`), and applications of consistency-restoring
rules (an object's class, a default that did not hold). ``explain`` first solves
the history as it is (CR rules and defaults still apply), then with exogenous
actions hypothesised before the current step: minimal sets (a CR rule, the
default) or every set (a choice, `--all`). When even that fails, the history is
relaxed record by record to name the fewest observations and happenings that no
explanation reconciles.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import clingo

from alc import ast, history
from alc.lower import instance_variables, literal_text, term_text
from alc.names import SETTLING, STEP
from alc.pipeline import Compiled
from alc.signature import EXOGENOUS
from alc.history import PROJECTION, Problem, plan_problem
from alc.solve import CARDINALITY, EVERY, MINIMAL, PlanResult, Session, Timing


@dataclass(frozen=True)
class Explanation:
    """Exogenous actions and CR rule applications, and the defaults that do not
    hold in it (their CR rules: the conclusion assumed false)."""

    exogenous: tuple[tuple[str, int], ...]        # (action, step)
    assumptions: tuple[tuple[str, str], ...]      # (CR rule, literal it concluded)
    defaults: tuple[tuple[str, str], ...] = ()    # (default, complement of its conclusion)

    @property
    def empty(self) -> bool:
        return not self.exogenous and not self.assumptions

    def to_json(self) -> dict:
        return {"exogenous": [{"action": a, "step": i} for a, i in self.exogenous],
                "assumptions": [{"rule": r, "literal": lit} for r, lit in self.assumptions],
                "defaults_not_holding": [{"default": d, "literal": lit} for d, lit in self.defaults]}


@dataclass
class ExplainResult:
    status: str                      # "consistent", "explained", "unexplainable"
    mode: str                        # "minimal" or "all"
    current_step: int
    explanations: list[Explanation] = field(default_factory=list)
    conflicts: list[ast.Span] = field(default_factory=list)
    timing: Timing = field(default_factory=Timing)

    def to_json(self) -> dict:
        return {
            "status": self.status,
            "mode": self.mode,
            "current_step": self.current_step,
            "explanations": [e.to_json() for e in self.explanations],
            "conflicts": [{"path": s.path, "line": s.line, "column": s.column,
                           "end_line": s.end_line, "end_column": s.end_column} for s in self.conflicts],
            "timing": self.timing.to_json(),
        }


def problem(compiled: Compiled) -> Problem:
    """What planning and diagnosis read of a compiled domain and its scenario."""
    now = compiled.lowered_scenario.current_step if compiled.lowered_scenario else 0
    return Problem(tuple(compiled.programs()), now, compiled.model.signature.agent_actions(),
                   _has_exogenous(compiled), compiled.model.restoring)


def plan_scenario(compiled: Compiled, max_steps: int, all_plans: bool = False,
                  sequential: bool = True, semantics: str = CARDINALITY,
                  deadline: float | None = None) -> PlanResult:
    """Shortest plans from the scenario's current step, as `alc plan` finds them
    (alc.history.plan_problem); ``deadline`` as in ``alc.solve.plan``: TimeLimit
    when it comes first."""
    return plan_problem(problem(compiled), max_steps, all_plans, sequential, semantics, deadline)


def _has_exogenous(compiled: Compiled) -> bool:
    return any(p.kind == EXOGENOUS for p in compiled.model.signature.actions())


def history_session(compiled: Compiled, semantics: str = CARDINALITY, horizon: int | None = None,
                    extra: str = "", fallback: str = MINIMAL, timing: Timing | None = None,
                    interface: bool = True, beyond_applications: bool = False,
                    deadline: float | None = None) -> tuple[Session, list] | None:
    """The history's answer sets, as recorded or explained (alc.history.history_session);
    ``deadline``: TimeLimit when it comes first (``alc.solve.Session``)."""
    return history.history_session(problem(compiled), semantics, horizon, extra, fallback, timing, interface,
                                   beyond_applications, deadline)


def explain(compiled: Compiled, every: bool = False, semantics: str = CARDINALITY,
            deadline: float | None = None) -> ExplainResult:
    """The minimal (or ``every``) explanation of the scenario's history; with the
    records no explanation reconciles if there is none. ``deadline``: TimeLimit
    when it comes first."""
    now = compiled.lowered_scenario.current_step
    result = ExplainResult("consistent", EVERY if every else MINIMAL, now)
    found = history_session(compiled, semantics, extra=PROJECTION, fallback=result.mode,
                            timing=result.timing, interface=False, beyond_applications=every,
                            deadline=deadline)
    if found is None:
        result.status = "unexplainable"
        result.conflicts = conflicts(compiled, deadline)
        return result
    session, models = found
    explanations = {_explanation(compiled, atoms): None for atoms in models}
    result.explanations = sorted(explanations, key=lambda e: (len(e.exogenous) + len(e.assumptions),
                                                              e.exogenous, e.assumptions, e.defaults))
    if session.explaining or any(not e.empty for e in result.explanations):
        result.status = "explained"
    return result


def conflicts(compiled: Compiled, deadline: float | None = None) -> list[ast.Span]:
    """The fewest observations and happenings whose removal lets the history be
    explained (under either CR semantics: ``smallest_relaxation``): each by its
    span in the scenario."""
    from alc.relax import smallest_relaxation

    culprits = smallest_relaxation(compiled, laws=False, deadline=deadline) or []
    return [c.span for c in culprits]


def _explanation(compiled: Compiled, atoms: list[clingo.Symbol]) -> Explanation:
    rules = {c.node.name.name: c.node for c in compiled.model.cr_rules + compiled.model.defaults}
    exogenous, assumptions, defaults = [], [], []
    for atom in atoms:
        if atom.name == "expl" and len(atom.arguments) == 2:
            exogenous.append((str(atom.arguments[0]), atom.arguments[1].number))
        elif atom.name == "alc_appl" and atom.arguments:
            instance = atom.arguments[0]
            node = rules.get(instance.name)
            if node is None:
                continue
            binding = dict(zip(instance_variables(node), (str(a) for a in instance.arguments)))
            if isinstance(node, ast.CrRule):
                assumptions.append((node.name.name, literal_text(node.head, binding)))
            else:
                defaults.append((node.name.name, literal_text(node.head, binding, flip=True)))
    return Explanation(tuple(sorted(exogenous, key=lambda e: (e[1], e[0]))), tuple(sorted(assumptions)),
                       tuple(sorted(defaults)))


@dataclass
class QueryResult:
    literal: str
    step: int | None
    answer: str                      # "true", "false", "unknown"
    holds_in: int                    # answer sets (projected onto the literal) where it holds
    complement_in: int               # where its complement holds
    answer_sets: int
    explained: bool
    after: int = 0                   # steps after the history's current step (a projection)

    def to_json(self) -> dict:
        return {"literal": self.literal, "step": self.step, "answer": self.answer,
                "holds_in": self.holds_in, "complement_in": self.complement_in,
                "answer_sets": self.answer_sets, "explained_history": self.explained,
                "steps_after_history": self.after}


def query(compiled: Compiled, literal: ast.Literal, step: int | None,
          semantics: str = CARDINALITY, deadline: float | None = None) -> QueryResult | None:
    """Whether a ground literal holds in every answer set of the (explained)
    history (true), its complement does in every one (false), or neither
    (unknown). Answer sets are projected onto the literal and its complement, so
    they are counted as distinct values, not as distinct models. None when the
    history has no answer set even with explanations. ``deadline``: TimeLimit
    when it comes first."""
    fluents = {p.name for p in compiled.model.signature.fluents()}
    atom = term_text(literal.atom)
    if literal.atom.name in fluents:
        # States are complete: a fluent is false where it does not hold (and in a
        # framed program -holds is only a falsity some law causes).
        now = compiled.lowered_scenario.current_step
        at = step if step is not None else now
        positive = f"holds({atom}, {at})"
        extra = f"#program step({STEP}).\n#project {positive} : {STEP} = {at}.\n"
        if at > now:
            # Projection: after the history nothing happens that it does not record
            # (the closed world for actions), so no agent action is chosen either,
            # as the planner would where the goal does not hold yet.
            extra += f"#program base.\n{SETTLING}.\n"
    else:
        now = at = None
        positive = atom
        extra = f"#project {positive}.\n#project -{atom}.\n"
    found = history_session(compiled, semantics, at, extra, beyond_applications=True, deadline=deadline)
    if found is None:
        return None
    session, models = found
    wanted = clingo.parse_term(positive)
    holds = [any(_same(a, wanted, False) for a in m) for m in models]
    against = ([not h for h in holds] if at is not None
               else [any(_same(a, wanted, True) for a in m) for m in models])
    answer = "true" if all(holds) else "false" if all(against) else "unknown"
    if literal.negated:
        answer = {"true": "false", "false": "true"}.get(answer, answer)
        holds, against = against, holds
    return QueryResult(("-" if literal.negated else "") + atom, at, answer, sum(holds), sum(against),
                       len(models), session.explaining, max(0, at - now) if at is not None else 0)


def _same(atom: clingo.Symbol, wanted: clingo.Symbol, negated: bool) -> bool:
    return (atom.name == wanted.name and atom.arguments == wanted.arguments
            and atom.positive == (not negated))
