"""Solving compiled programs with clingo's Python API.

The program is grounded one step at a time (``base``, then ``step(t)``,
``sequential(t)`` and ``check(t)`` for t = 0, 1, ...), and solved under the
external ``query(t)`` from the current step on; the first satisfiable horizon
gives the shortest plans. Models are copied out inside ``on_model``: a
``clingo.Model`` is never kept.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import clingo

from alc.diagnostics import Diagnostics

MESSAGE_LIMIT = 20


@dataclass
class Timing:
    ground_seconds: float = 0.0
    solve_seconds: float = 0.0


@dataclass(frozen=True)
class Step:
    step: int
    actions: tuple[str, ...]


@dataclass
class PlanResult:
    status: str                      # "found", "no-plan", "inconsistent"
    start: int
    max_steps: int
    length: int | None = None
    plans: list[tuple[Step, ...]] = field(default_factory=list)
    timing: Timing = field(default_factory=Timing)

    def to_json(self) -> dict:
        return {
            "status": self.status,
            "start_step": self.start,
            "max_steps": self.max_steps,
            "length": self.length,
            "plan": [_step_json(s) for s in self.plans[0]] if self.plans else None,
            "plans": [[_step_json(s) for s in plan] for plan in self.plans],
            "timing": {"ground_seconds": round(self.timing.ground_seconds, 6),
                       "solve_seconds": round(self.timing.solve_seconds, 6)},
        }


def _step_json(step: Step) -> dict:
    return {"step": step.step, "actions": list(step.actions)}


class ClingoMessages:
    """The logger for clingo.Control: keeps errors, drops informational notes."""

    def __init__(self):
        self.errors: list[str] = []

    def __call__(self, code: clingo.MessageCode, message: str) -> None:
        if code in (clingo.MessageCode.RuntimeError, clingo.MessageCode.OperationUndefined,
                    clingo.MessageCode.VariableUnbounded, clingo.MessageCode.GlobalVariable,
                    clingo.MessageCode.FileIncluded):
            self.errors.append(message.strip())
        elif code == clingo.MessageCode.Other and "error" in message:
            self.errors.append(message.strip())


class Session:
    """One clingo control over the compiled programs, grown one step at a time."""

    def __init__(self, programs: list[str], arguments: list[str] | None = None,
                 sequential: bool = True):
        self.messages = ClingoMessages()
        self.control = clingo.Control(arguments or [], logger=self.messages,
                                      message_limit=MESSAGE_LIMIT)
        self.sequential = sequential
        self.horizon = -1
        self.timing = Timing()
        for index, text in enumerate(programs):
            self.control.add("base", [], text)
        self._ground([("base", [])])

    def _ground(self, parts) -> None:
        started = time.perf_counter()
        self.control.ground(parts)
        self.timing.ground_seconds += time.perf_counter() - started

    def grow(self, horizon: int) -> None:
        """Ground ``step``, ``sequential`` and ``check`` up to ``horizon``."""
        while self.horizon < horizon:
            self.horizon += 1
            t = clingo.Number(self.horizon)
            parts = [("step", [t]), ("check", [t])]
            if self.sequential:
                parts.insert(1, ("sequential", [t]))
            self._ground(parts)

    def solve(self, on_model, assumptions=(), query: int | None = None) -> clingo.SolveResult:
        if query is not None:
            self.control.assign_external(clingo.Function("query", [clingo.Number(query)]), True)
        started = time.perf_counter()
        try:
            return self.control.solve(on_model=on_model, assumptions=list(assumptions))
        finally:
            self.timing.solve_seconds += time.perf_counter() - started
            if query is not None:
                self.control.release_external(clingo.Function("query", [clingo.Number(query)]))


def plan(programs: list[str], start: int, agent_actions: frozenset[str], max_steps: int,
         all_plans: bool = False, sequential: bool = True) -> PlanResult:
    """Shortest plans from ``start``: at most ``max_steps`` actions."""
    arguments = ["--models=0", "--project=project"] if all_plans else ["--models=1"]
    session = Session(programs + ([_projection(agent_actions)] if all_plans else []),
                      arguments, sequential)
    result = PlanResult("no-plan", start, max_steps)
    session.grow(start)
    if not _consistent(session):
        result.status = "inconsistent"
        result.timing = session.timing
        return result
    for horizon in range(start, start + max_steps + 1):
        session.grow(horizon)
        found: dict[tuple[Step, ...], None] = {}

        def on_model(model: clingo.Model) -> None:
            found[_plan_of(model.symbols(atoms=True), start, agent_actions)] = None

        session.solve(on_model, query=horizon)
        if found:
            result.status = "found"
            result.length = horizon - start
            result.plans = sorted(found, key=_plan_key)
            break
    result.timing = session.timing
    return result


def _consistent(session: Session) -> bool:
    """Whether the history up to the current step has an answer set at all."""
    holder = []
    session.solve(lambda model: holder.append(True) or False)
    return bool(holder)


def _projection(agent_actions: frozenset[str]) -> str:
    """Project answer sets onto the planned agent actions: one model per plan."""
    return ("#program step(t).\n"
            "#project occurs(A, t-1) : action(agent, A), alc_now(N), t-1 >= N.\n")


def _plan_of(symbols, start: int, agent_actions: frozenset[str]) -> tuple[Step, ...]:
    by_step: dict[int, list[str]] = {}
    for symbol in symbols:
        if symbol.name == "occurs" and len(symbol.arguments) == 2 and symbol.positive:
            action, step = symbol.arguments
            if step.type == clingo.SymbolType.Number and step.number >= start \
                    and action.name in agent_actions:
                by_step.setdefault(step.number, []).append(str(action))
    return tuple(Step(step, tuple(sorted(actions))) for step, actions in sorted(by_step.items()))


def _plan_key(plan: tuple[Step, ...]):
    return [(s.step, s.actions) for s in plan]


def report_clingo_errors(messages: ClingoMessages, diagnostics: Diagnostics) -> None:
    for message in messages.errors:
        diagnostics.report("clingo-message", None, message)
