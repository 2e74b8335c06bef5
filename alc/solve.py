"""Solving compiled programs with clingo's Python API.

The program is grounded step by step (``base``, then ``step(t)`` with the parts
a ``Mode`` asks for, t = 0, 1, ..., several steps to a ground call), and solved
under the external ``query(t)`` for each horizon from the current step on; the
first satisfiable horizon gives the shortest plans. Models are copied out inside ``on_model``: a ``clingo.Model`` is
never kept.

A ``deadline`` (a ``time.monotonic()`` value, or None for none) bounds a
session's work: a solve still running at the deadline is cancelled, and
``TimeLimit`` raised. clingo 5 cannot interrupt grounding (``Control.interrupt``
stops only a solve), so the deadline is checked before and after each ground
call: one ground call may run past it. This module imports nothing of the
compiler's front end, so that the runtime may use it.
"""

from __future__ import annotations

import re
import threading
import time
from collections.abc import Iterable, Mapping
from contextlib import contextmanager
from dataclasses import dataclass, field, replace

import clingo
import clingo.ast

from alc import guard
from alc.errors import HistoryMismatch, SolveError, TimeLimit, Unfinished  # noqa: F401 (alc.solve's own)
from alc.names import OCCURS, STEP

MESSAGE_LIMIT = 20
# Projection onto the applications of CR rules (in base, and in initial(t) for
# the initial state): answer sets that differ elsewhere count once.
PROJECT_APPLICATIONS = (
    "#project alc_appl(X) : alc_appl(X).\n"
    f"#program initial({STEP}).\n"
    f"#project alc_appl(X) : alc_appl(X), {STEP} = 0.\n"
)
CARDINALITY, SUBSET = "cardinality", "subset"
MINIMAL, EVERY = "minimal", "all"


@dataclass(frozen=True)
class Mode:
    """Which program parts to ground at each step, and how clingo searches.

    sequential: one agent action per planned step.
    semantics:  CR rules minimised by count (cardinality) or by inclusion (subset).
    diagnosis:  None, or exogenous actions before the current step, minimal or all.
    restoring:  the program has CR rules or defaults, so it is optimised.
    interface:  holds/2, -holds/2, occurs/2 and -occurs/2 are derived (the part
                interface(t)), for readers of answer sets; planning reads each
                action's predicate.
    records:    the parts about the past are grounded up to this step (None: at
                every step): history(t), and the diagnosis and CR-rule parts,
                whose applications are all in base, at step 0 or before the
                current step. A planner sets it to the current step, after which
                there are no records and nothing to explain: each part costs gringo
                something at every ground call, whatever it derives.
    """

    sequential: bool = True
    semantics: str = CARDINALITY
    diagnosis: str | None = None
    restoring: bool = False
    interface: bool = True
    records: int | None = None

    def parts(self, t: int) -> list[tuple[str, list]]:
        number = [clingo.Number(t)]
        parts = [("step", number)] + [("initial", number)] * (t == 0)
        past = self.records is None or t <= self.records
        if past:
            parts.append(("history", number))
        parts.append(("sequential" if self.sequential else "concurrent", number))
        if past and self.diagnosis == MINIMAL:
            parts.append(("diagnose", number))
        elif past and self.diagnosis == EVERY:
            parts.append(("diagnose_all", number))
        if past and (self.restoring or self.diagnosis is not None):
            parts.append((self.semantics, number))
        parts.append(("check", number))
        if self.interface:
            parts.append(("interface", number))
        return parts

    @property
    def optimises(self) -> bool:
        return self.semantics == CARDINALITY and (self.restoring or self.diagnosis == MINIMAL)

    def arguments(self, every_model: bool, project: bool) -> list[str]:
        # Choice rules kept as clingo's own constraints, not translated (dynamic,
        # by default), and no notes on atoms with no rule (ClingoMessages drops
        # them, after clingo has formatted them): 2 to 7% off a small plan
        # (docs/performance.md).
        arguments = [f"--models={0 if every_model else 1}", "--trans-ext=no", "--warn=no-atom-undefined"]
        if self.optimises:
            arguments.append("--opt-mode=optN")
        if self.semantics == SUBSET:
            arguments += ["--heuristic=Domain", "--enum-mode=domRec"]
        if project:
            arguments.append("--project=project")
        return arguments


@dataclass
class Timing:
    ground_seconds: float = 0.0
    solve_seconds: float = 0.0

    def add(self, other: Timing) -> None:
        self.ground_seconds += other.ground_seconds
        self.solve_seconds += other.solve_seconds

    def to_json(self) -> dict:
        return {"ground_seconds": round(self.ground_seconds, 6),
                "solve_seconds": round(self.solve_seconds, 6)}


class ClingoMessages:
    """The logger for clingo.Control: keeps errors, drops informational notes."""

    def __init__(self):
        self.errors: list[str] = []

    def __call__(self, code: clingo.MessageCode, message: str) -> None:
        if code in (clingo.MessageCode.RuntimeError, clingo.MessageCode.OperationUndefined,
                    clingo.MessageCode.VariableUnbounded, clingo.MessageCode.GlobalVariable,
                    clingo.MessageCode.FileIncluded) or \
                (code == clingo.MessageCode.Other and "error" in message):
            # A program parsed by clingo.ast is `<string>` where the text added
            # as such is `<block>` (alc.solve._load): the same name for both.
            self.errors.append(_PARSED_NAME.sub("<block>:", message.strip()))


_PARSED_NAME = re.compile(r"<string>:(?=\d)")


def check_deadline(deadline: float | None) -> None:
    """TimeLimit if ``deadline`` has come (None: never)."""
    if deadline is not None and time.monotonic() >= deadline:
        raise TimeLimit(deadline)


def solve_within(control: clingo.Control, deadline: float | None, **arguments) -> clingo.SolveResult:
    """``control.solve(**arguments)``, cancelled at ``deadline`` with TimeLimit.
    Without a deadline, the plain call: an asynchronous solve starts a thread.
    With one, ``on_model`` runs in clingo's solving thread."""
    if deadline is None:
        return control.solve(**arguments)
    remaining = deadline - time.monotonic()
    if remaining <= 0:
        raise TimeLimit(deadline)
    with control.solve(async_=True, **arguments) as handle:
        if not handle.wait(remaining):
            handle.cancel()
            raise TimeLimit(deadline)
        return handle.get()


def ground_within(control: clingo.Control, parts, deadline: float | None) -> None:
    """``control.ground(parts)`` if ``deadline`` has not come, then TimeLimit if
    it came meanwhile (clingo 5 cannot interrupt grounding)."""
    check_deadline(deadline)
    control.ground(parts)
    check_deadline(deadline)


class Session:
    """One clingo control over the compiled programs, grown step by step.

    Parts that must be ground but need not be yet (base, a constraint added by
    ``settle``) wait for the next ground call, or the next solve: each ground call
    costs gringo something for every rule of its parts, whatever they derive."""

    def __init__(self, programs: list[str], mode: Mode = Mode(), every_model: bool = False,
                 extra: str = "", project: bool = False, only_mode: bool = False,
                 deadline: float | None = None):
        """``only_mode``: give clingo only base and the parts the mode grounds (the
        compiled programs' other parts, such as relevance(t) and state(t), cost
        parsing time); ``extra`` is always given whole. ``deadline``: a
        ``time.monotonic()`` value after which grounding and solving raise
        TimeLimit (the module's docstring says how closely)."""
        self.deadline = deadline
        self.messages = ClingoMessages()
        self.programs = programs
        self.mode = mode
        self.control = clingo.Control(mode.arguments(every_model, project), logger=self.messages,
                                      message_limit=MESSAGE_LIMIT)
        self._models = "0" if every_model else "1"
        self.horizon = -1
        # With a diagnosis in the mode: whether it is held back (the external
        # alc_as_recorded), so that the history is first solved as recorded. Once
        # the diagnosis is let in, the external is released (false for good), which
        # lets clingo simplify it away.
        self.as_recorded = False
        self._released = False
        # The agent's actions after the current step (the external alc_settling):
        # FREE (never held), HELD (true while ``settle`` solves) or, once a query
        # has released the external, RELEASED for good.
        self._actions = _FREE
        # Whether clingo optimises: until ``settle`` bounds the cost and stops it
        # (read from clingo's configuration at every solve, about 15 µs a read).
        self._optimising = mode.optimises
        # Program literals every solve assumes (``settle`` with no CR rule applied:
        # each application false).
        self._assumptions: list[int] = []
        self.timing = Timing()
        if only_mode:
            wanted = frozenset({"base"} | {name for t in (0, 1) for name, _ in mode.parts(t)})
            programs = [_sections(text, wanted) for text in programs]
        try:
            for text in programs + ([extra] if extra else []):
                _load(self.control, text, self.messages)
        except RuntimeError:
            raise SolveError(self.messages.errors) from None
        check_deadline(deadline)
        self._pending: list = [("base", [])]

    def _ground(self, parts) -> None:
        """Ground ``parts``, with the parts that wait, in one call."""
        parts, self._pending = self._pending + list(parts), []
        started = time.perf_counter()
        try:
            if self.deadline is None:
                self.control.ground(parts)
            else:
                ground_within(self.control, parts, self.deadline)
        except RuntimeError:
            raise SolveError(self.messages.errors) from None
        finally:
            self.timing.ground_seconds += time.perf_counter() - started

    def grow(self, horizon: int, also=()) -> None:
        """Ground the mode's parts for every step up to ``horizon``, and the parts
        ``also``, in one call: clingo's work per ground call grows with the program
        already there, so a history of n steps grounds several times faster at once
        than step by step."""
        if self.horizon >= horizon and not also:
            return
        parts = [part for t in range(self.horizon + 1, horizon + 1) for part in self.mode.parts(t)]
        self.horizon = max(self.horizon, horizon)
        self._ground(parts + list(also))

    def _solve(self, keep, query: int | None = None) -> list:
        """``keep(model)`` of every model found (only proven-optimal ones while
        optimising), copied out inside the callback; timed."""
        found = []
        optimising = self._optimising

        def on_model(model: clingo.Model) -> None:
            # With nothing to minimise in the ground program (no CR rule, no step
            # before the current one to assume an action at), clingo proves no
            # optimality: the model has no cost, and is optimal.
            if not optimising or model.optimality_proven or not model.cost:
                found.append(keep(model))

        if self._pending:
            self._ground([])
        if self.mode.diagnosis is not None and not self._released:
            if self.as_recorded:
                self.control.assign_external(_AS_RECORDED, True)
            else:
                self.control.release_external(_AS_RECORDED)
                self._released = True
        if self._actions == _HELD and query is not None:
            self.control.release_external(_SETTLING)
            self._actions = _RELEASED
        elif self._actions == _HELD:
            self.control.assign_external(_SETTLING, True)
        # query(h)'s literal, looked up once for assigning and releasing it.
        atom = self.control.symbolic_atoms[_query(query)] if query is not None else None
        if atom is not None:
            self.control.assign_external(atom.literal, True)
        started = time.perf_counter()
        try:
            if self.deadline is None:
                self.control.solve(on_model=on_model, assumptions=self._assumptions)
            else:
                solve_within(self.control, self.deadline, on_model=on_model, assumptions=self._assumptions)
        finally:
            self.timing.solve_seconds += time.perf_counter() - started
            if atom is not None:
                self.control.release_external(atom.literal)
        return found

    def as_recorded_first(self, attempt):
        """``attempt()`` with the history as recorded; if that finds nothing and a
        diagnosis is held back, again with the diagnosis let in."""
        found = attempt()
        if not found and self.as_recorded:
            self.as_recorded = False
            found = attempt()
        return found

    @property
    def explaining(self) -> bool:
        """Whether exogenous actions may be assumed to explain the history."""
        return self.mode.diagnosis is not None and not self.as_recorded

    def models(self, query: int | None = None, shown: bool = False) -> list[list[clingo.Symbol]]:
        """The atoms of every model found (only proven-optimal ones when optimising),
        or only those the program's #show statements show."""
        if shown:
            return self._solve(lambda model: list(model.symbols(shown=True)), query)
        return self._solve(lambda model: list(model.symbols(atoms=True)), query)

    def settle(self) -> bool:
        """Solve the history grown so far on its own and fix its explanations for
        what follows: a plan may not explain the history differently to reach its
        goal. False if the history has no answer set. The steps ground after the
        current one take no agent action meanwhile (the external alc_settling,
        released by the first query): they only keep the current state, so they
        neither make the history inconsistent nor change what explains it, and a
        planner grounds them in the same call as the history."""
        self._hold_actions()
        if self.mode.semantics == SUBSET and (self.mode.restoring or self.mode.diagnosis == MINIMAL):
            return self._settle_subset()
        if self._models != "1":
            self.control.configuration.solve.models = "1"
        first = self._solve(lambda model: list(model.cost))
        if self._models != "1":
            self.control.configuration.solve.models = self._models
        if not first:
            return False
        if self.mode.optimises:
            # From now on, every model of at most the history's cost, and no more
            # optimising: clingo bounds the cost of the #minimize statements (CR
            # rules applied, exogenous actions assumed), which costs no ground call
            # and none of the work clingo then does on the whole program before the
            # next solve.
            cost = first[0]
            self.control.configuration.solve.opt_mode = \
                "enum," + ",".join(str(level) for level in cost) if cost else "ignore"
            self._optimising = False
        return True

    def _settle_subset(self) -> bool:
        """Subset-minimal explanations: the plan keeps to one of them."""
        probe = Session(self.programs, self.mode, every_model=True, project=True,
                        extra=PROJECT_APPLICATIONS
                        + f"#program step({STEP}).\n#project alc_appl(X) : alc_appl(X), {STEP} > 0.\n", only_mode=True,
                        deadline=self.deadline)
        probe.as_recorded = self.as_recorded
        probe._hold_actions()
        probe.grow(self.horizon)
        sets = {frozenset(str(a) for a in atoms if a.name == "alc_appl") for atoms in probe.models()}
        self.timing.add(probe.timing)
        if not sets:
            return False
        union = sorted(set().union(*sets))
        # The explanations are now fixed, and minimal: enumerating by domRec would
        # give one model per set of CR rule applications (each model's set rules out
        # every model with that set or more), so `--all` would list one plan per
        # explanation.
        self.control.configuration.solve.enum_mode = "auto"
        if not union:
            self._apply_none()
            return True
        lines = [f"alc_allowed({atom[len('alc_appl('):-1]})." for atom in union]
        lines.append(":- alc_appl(X), not alc_allowed(X).")
        for index, chosen in enumerate(sorted(sets, key=sorted)):
            body = [atom for atom in sorted(chosen)] + [f"not {atom}" for atom in union if atom not in chosen]
            lines.append(f"alc_match({index})" + (f" :- {', '.join(body)}." if body else "."))
        lines.append(":- " + ", ".join(f"not alc_match({i})" for i in range(len(sets))) + ".")
        self._add_and_ground("alc_settled", "\n".join(lines) + "\n")
        return True

    def _apply_none(self) -> None:
        """No CR rule, default exception or assumed exogenous action applies from now
        on: each application ground so far is assumed false at every solve. (The
        same as a constraint added for it, which covers the atoms ground when it is,
        and all of them are: the applications are in base, at step 0 and before
        the current step; but it costs no ground call.)"""
        self._assumptions = [-atom.literal for atom in self.control.symbolic_atoms.by_signature("alc_appl", 1)]

    def _hold_actions(self) -> None:
        """Hold back the agent's actions after the current step from the next solve
        on (once a query has let them in, for good, they stay)."""
        if self._actions == _FREE:
            self._actions = _HELD

    def add_part(self, part: str, text: str) -> None:
        """Add a part without parameters (facts, say), ground with the next ground
        call or before the next solve."""
        self._add_and_ground(part, text)

    def _add_and_ground(self, part: str, text: str) -> None:
        """Add a part, to be ground with the next ground call or before the next solve."""
        guard.check(text)
        try:
            self.control.add(part, [], text)
        except RuntimeError:
            raise SolveError(self.messages.errors) from None
        self._pending.append((part, []))


def _sections(text: str, wanted: frozenset[str]) -> str:
    """The program's text without the parts not in ``wanted``: a part runs from
    its `#program name(..).` line, at the start of a line as alc writes it, to
    the next one. (Kept: a planner, or a robot replanning, solves the same
    programs again and again.)"""
    found = _SECTIONS.recall((text, wanted), len(text))
    if found is None:
        found = _cut(text, wanted)
        _SECTIONS.keep((text, wanted), len(text), found)
    return found


def _cut(text: str, wanted: frozenset[str]) -> str:
    kept, keep = [], True
    for section in _PROGRAM.split(text):
        if section.startswith("#program"):
            header = section.split("\n", 1)[0][len("#program"):]
            keep = header.split("(")[0].strip(" .") in wanted
        if keep:
            kept.append(section)
    return "".join(kept)


_PROGRAM = re.compile(r"(?m)^(?=#program\b)")


def _load(control: clingo.Control, text: str, logger) -> None:
    """Add a program's text to ``control``. A text given again in this process (a
    planner that plans again, as a robot replans after each action, with the same
    domain program) is added as the statements clingo parsed it into the time
    before, which is about a quarter of the time of parsing it again (0.6 against
    2.2 ms for the restaurant's parts a plan grounds). A text seen once is only
    remembered (by its hash), so that a process that plans once pays nothing more.
    clingo names a text it parses `<block>` and one that clingo.ast parses
    `<string>`: ClingoMessages names both `<block>`. A text that holds what alc
    does not write is refused (``guard.Refused``) before clingo sees it."""
    guard.check(text)
    statements = _PARSED.recall(text, len(text))
    if statements is None:
        if _SEEN.recall(hash(text), len(text)) is None:
            _SEEN.keep(hash(text), len(text), True)
            control.add("base", [], text)
            return
        statements = []
        clingo.ast.parse_string(text, statements.append, logger=logger, message_limit=MESSAGE_LIMIT)
        # clingo 5.8 parses each comment into a statement too: a call less each.
        statements = [s for s in statements if s.ast_type != _COMMENT]
        _PARSED.keep(text, len(text), statements)
    with clingo.ast.ProgramBuilder(control) as builder:
        for statement in statements:
            builder.add(statement)


class _Kept:
    """A few values kept by key, the last used last, for texts of at most LIMIT
    characters (the statements of a program take several times its text's
    memory); the language server lints in a thread."""

    SIZE, LIMIT = 8, 1_000_000
    _lock = threading.Lock()   # one for every _Kept: programs_forgotten takes them all

    def __init__(self):
        self.values: dict = {}

    def __contains__(self, key) -> bool:
        return key in self.values

    def recall(self, key, length: int):
        """The value kept for ``key`` (now the last used), or None."""
        if length > self.LIMIT:
            return None
        with self._lock:
            value = self.values.pop(key, None)
            if value is not None:
                self.values[key] = value
            return value

    def keep(self, key, length: int, value) -> None:
        if length > self.LIMIT:
            return
        with self._lock:
            self.values[key] = value
            while len(self.values) > self.SIZE:
                del self.values[next(iter(self.values))]


# What is kept of the programs given: the hashes of the texts seen, the statements
# of those seen twice, and the parts of a text a mode grounds.
_SEEN, _PARSED, _SECTIONS = _Kept(), _Kept(), _Kept()


@contextmanager
def programs_forgotten():
    """Inside, no program text has been seen, as in a new process; after, what was
    remembered before is remembered again (bench_plan's cold plans)."""
    kept = (_SEEN, _PARSED, _SECTIONS)
    with _Kept._lock:
        saved = [k.values for k in kept]
        for k in kept:
            k.values = {}
    try:
        yield
    finally:
        with _Kept._lock:
            for k, values in zip(kept, saved):
                k.values = values


_COMMENT = getattr(clingo.ast.ASTType, "Comment", None)
_AS_RECORDED = clingo.Function("alc_as_recorded")
_SETTLING = clingo.Function("alc_settling")
_FREE, _HELD, _RELEASED = "free", "held", "released"


def _query(step: int) -> clingo.Symbol:
    return clingo.Function("query", [clingo.Number(step)])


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
    assumed: list[str] = field(default_factory=list)
    timing: Timing = field(default_factory=Timing)

    def to_json(self) -> dict:
        return {
            "status": self.status,
            "start_step": self.start,
            "max_steps": self.max_steps,
            "length": self.length,
            "plan": [_step_json(s) for s in self.plans[0]] if self.plans else None,
            "plans": [[_step_json(s) for s in plan] for plan in self.plans],
            "explained_by": self.assumed,
            "timing": self.timing.to_json(),
        }


def _step_json(step: Step) -> dict:
    return {"step": step.step, "actions": list(step.actions)}


def plan(programs: list[str], start: int, agent_actions: Mapping[str, int], max_steps: int,
         all_plans: bool = False, sequential: bool = True, mode: Mode | None = None,
         ahead: bool = True, fallback: str | None = None, deadline: float | None = None) -> PlanResult:
    """Shortest plans from ``start`` of at most ``max_steps`` actions; ``agent_actions``
    maps each agent action's name to its number of arguments; ``start`` is the
    history's current step (HistoryMismatch if the history runs further or ends
    earlier). Returns status
    "inconsistent" when the history up to ``start`` has no answer set in ``mode``,
    or, with a ``fallback`` diagnosis (MINIMAL), not even when it is explained by
    it: the history is first solved as recorded, in a session without the
    diagnosis, and explained, in a second session, only if it must be.

    Each ground call costs gringo something for every rule of its parts, whatever
    the number of steps, so with ``ahead`` the horizon is grounded ahead of the
    one asked, by as many steps as are planned already (at most twice the steps
    needed, in a logarithmic number of calls). A solve under query(h) with later
    steps grounded has the same plans: once the goal holds, the agent does nothing
    and the state stays as it is. Without ``ahead``, one step a horizon.

    The plan is read off each action's predicate, `alc_occurs_a(X.., I)`: occurs/2
    is derived in interface(t), which planning does not ground. (A textbook
    program, whose actions are occurs/2 itself, is read the same way.)

    ``deadline``: a ``time.monotonic()`` value; TimeLimit if the plans are not
    found by then (see the module's docstring)."""
    mode = replace(mode or Mode(sequential=sequential), interface=False, records=start)
    if start == 0:
        # No step before the start, so no exogenous action to assume: diagnose(t)
        # would ground nothing, and explaining would only repeat the first solve.
        mode, fallback = replace(mode, diagnosis=None), None
    elif fallback is not None and mode.diagnosis is None:
        mode = replace(mode, diagnosis=fallback)
    else:
        fallback = None
    recorded = None
    if fallback is not None:
        # The history as recorded first, in a session without the diagnosis: it
        # is explained only where it has no answer set, and grounding what could
        # explain it costs what the exogenous actions could do at every step of
        # the history (a person walking to any of a thousand areas), whether it
        # is needed or not. Where it is, a second session explains it.
        recorded = plan(programs, start, agent_actions, max_steps, all_plans, mode=replace(mode, diagnosis=None),
                        ahead=ahead, deadline=deadline)
        if recorded.status != "inconsistent":
            return recorded
    # Only what a plan is read from is shown: copying every atom of each model out
    # of clingo cost more than solving a small instance.
    shown = "#show occurs/2.\n#show expl/2.\n" + "".join(
        f"#show {OCCURS}{name}/{arity + 1}.\n" for name, arity in sorted(agent_actions.items()))
    session = Session(programs, mode, every_model=all_plans,
                      extra=shown + (_projection(agent_actions) if all_plans else ""), project=all_plans,
                      only_mode=True, deadline=deadline)
    result = PlanResult("no-plan", start, max_steps)
    if recorded is not None:
        session.timing.add(recorded.timing)
    limit = start + max_steps
    # The history and the first planned steps in one ground call: each call costs
    # gringo something for every rule of its parts, which on a small domain is
    # more than a step's rules derive.
    session.grow(min(limit, start + 2) if ahead else start)
    now = max((a.symbol.arguments[0].number for a in session.control.symbolic_atoms.by_signature("alc_now", 1)),
              default=start)
    if now > start:
        # The history would be settled, and its records ground, only up to start.
        raise HistoryMismatch(f"a plan from step {start} is asked for, but the history runs to step {now}")
    if now < start:
        # The steps between would be planned too, with no record of what happened.
        raise HistoryMismatch(f"a plan from step {start} is asked for, but the history ends at step {now}")
    if not session.as_recorded_first(session.settle):
        result.status = "inconsistent"
        result.timing = session.timing
        return result
    for horizon in range(start, limit + 1):
        if horizon > session.horizon:
            session.grow(min(limit, horizon + (horizon - start)) if ahead else horizon)
        models = session.models(query=horizon, shown=True)
        if models:
            plans = {_plan_of(atoms, start, agent_actions): None for atoms in models}
            result.status = "found"
            result.length = horizon - start
            result.plans = sorted(plans, key=lambda p: [(s.step, s.actions) for s in p])
            result.assumed = sorted({str(a) for a in models[0] if a.name == "expl" and len(a.arguments) == 2})
            break
    result.timing = session.timing
    return result


def only_these_actions(actions: Iterable[tuple[str, int]]) -> str:
    """A program that makes the given agent actions happen at their steps and
    rules out every other agent action, so that every answer set follows this one
    plan (the runtime's transitions and alc's ground relevance read one plan)."""
    facts = "".join(f"hpd({action}, {step}).\n" for action, step in actions)
    return ("#program base.\n" + facts + f"#program step({STEP}).\n"
            # Not action/2, which is in the signature part: an occurrence neither
            # recorded nor explained (expl: an exogenous action assumed) is an agent's.
            f":- occurs(A, {STEP}-1), not hpd(A, {STEP}-1), not expl(A, {STEP}-1), {STEP} > 0.\n")


def _projection(agent_actions: Mapping[str, int]) -> str:
    """For --all: project the models onto the agent's actions from the current
    step on, so that each plan comes once."""
    # occurs/2 after the current step is an agent's action (exogenous ones are
    # assumed before it only): a textbook program's actions.
    before = f"{STEP}-1"
    text = f"#program step({STEP}).\n#project occurs(A, {before}) : occurs(A, {before}), alc_now(N), {before} >= N.\n"
    for name, arity in sorted(agent_actions.items()):
        atom = f"{OCCURS}{name}({''.join(f'X{i}, ' for i in range(arity))}{before})"
        text += f"#project {atom} : {atom}, alc_now(N), {before} >= N.\n"
    return text


def _plan_of(symbols, start: int, agent_actions: Mapping[str, int]) -> tuple[Step, ...]:
    by_step: dict[int, set[str]] = {}
    for symbol in symbols:
        if symbol.type != clingo.SymbolType.Function:
            continue
        text = str(symbol)
        if text.startswith(OCCURS):
            # `alc_occurs_a(X.., I)`, as alc writes it, read off its text (one call
            # into clingo): the step is the last argument, a number, so the action
            # is what comes before its comma.
            head, comma, step = text[len(OCCURS):-1].rpartition(",")
            if comma:
                action, name = head + ")", head.partition("(")[0]
            else:
                action, _, step = step.partition("(")
                name = action
        elif symbol.name == "occurs" and symbol.positive and len(symbol.arguments) == 2:
            argument, number = symbol.arguments
            if argument.type != clingo.SymbolType.Function:
                continue
            action, name, step = str(argument), argument.name, str(number)
        else:
            continue
        if step.isdigit() and int(step) >= start and name in agent_actions:
            by_step.setdefault(int(step), set()).add(action)
    return tuple(Step(step, tuple(sorted(actions))) for step, actions in sorted(by_step.items()))
