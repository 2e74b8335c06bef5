"""One transition <s1, a, s2> of a plan, read off the compiled program with clingo.

``from_history`` loads the artifact's programs, makes the given actions (and no
other agent actions) happen, grounds ``base``, ``step(t)``, ``cardinality(t)``
(the preferred answer sets, when the domain has defaults or CR rules) and the
compiler's ``relevance(t)`` part, and reads, from the brave consequences of the
preferred answer sets, for each transition, the relevant objects and fluents (in
some preferred answer set) and each relevant fluent's value before and after:
True or False when every preferred answer set agrees, None when they differ
(the history leaves it unknown).

``from_states`` does the same for two states given as their true basic atoms,
completed by the program's ``state(t)`` part instead of the transition rules:
it is how a robot with its own state estimate, or a benchmark on a domain too
large to ground over a horizon, asks what is relevant.

Each takes a ``deadline`` (a ``time.monotonic()`` value, default None: none),
honoured as ``alc.solve`` honours it: a solve running at the deadline is
cancelled, the deadline is checked between ground calls (clingo 5 cannot
interrupt one), and ``alc.solve.TimeLimit`` is raised.
"""

from __future__ import annotations

from dataclasses import dataclass
from types import MappingProxyType
from typing import Iterable, Mapping

import clingo

from alc import guard
from alc.errors import NoAnswerSet, SolveError
from alc.names import HOLDS, OCCURS, STEP
from alc.runtime.history import Record
from alc.runtime.manifest import Manifest
from alc.solve import _sections, ground_within, only_these_actions, solve_within

VALUE, CANDIDATE = "alc_runtime_value", "alc_runtime_candidate"
MESSAGE_LIMIT = 20


@dataclass(frozen=True, slots=True)
class Transition:
    """The relevant part of the transition from ``step`` to ``step + 1``."""

    step: int
    actions: tuple[str, ...]
    objects: frozenset[str]
    fluents: tuple[str, ...]
    before: Mapping[str, bool | None]
    after: Mapping[str, bool | None]
    members: Mapping[str, frozenset[str]]

    def expected(self) -> dict[str, bool]:
        """The relevant literals the action is expected to change: atom -> new value."""
        return {atom: value for atom, value in self.after.items()
                if value is not None and self.before.get(atom) != value}


def _readout(manifest: Manifest, sorts: Iterable[str]) -> str:
    names = manifest.relevance
    shows = [f"#show {names.object}/2.", f"#show {names.fluent}/2.", f"#show {VALUE}/4.",
             "#show occurs/2."] + [f"#show {sort}/1." for sort in sorted(sorts)]
    return "\n".join(shows) + "\n"


def _values(control: clingo.Control, manifest: Manifest, relevant: list[clingo.Symbol],
            errors: list[str], deadline: float | None = None) -> list[list[clingo.Symbol]]:
    """A second solve: the values before and after of every fluent relevant in
    some preferred answer set (relevance differs between answer sets: a fluent
    that does not change in one is not relevant there)."""
    facts = "".join(f"{CANDIDATE}({s.arguments[0]}, {s.arguments[1]}).\n" for s in relevant
                    if s.name == manifest.relevance.fluent)
    text = facts + _value_rules(CANDIDATE)
    guard.check(text)
    control.add(CANDIDATE, [], text)
    _ground(control, [(CANDIDATE, [])], errors, deadline)
    return _preferred_models(control, deadline)


def _value_rules(fluents: str) -> str:
    """alc_runtime_value(F, I, before|after, true|false) for the fluents F of ``fluents(F, I)``."""
    # `not holds`, not `-holds`: states are complete, and a lookup beats an index.
    return "".join(f"{VALUE}(F, I, {when}, {value}) :- {fluents}(F, I), {sign}holds(F, I{shift}).\n"
                   for when, shift in (("before", ""), ("after", "+1"))
                   for value, sign in (("true", ""), ("false", "not ")))


def _schema_sorts(manifest: Manifest) -> frozenset[str]:
    return frozenset().union(*(s.sorts() for s in manifest.schemas.values()))


def _control(arguments: list[str], texts: list[str]) -> tuple[clingo.Control, list[str]]:
    errors: list[str] = []

    def logger(code: clingo.MessageCode, message: str) -> None:
        if code not in (clingo.MessageCode.AtomUndefined, clingo.MessageCode.Other) or "error" in message:
            errors.append(message.strip())

    control = clingo.Control(arguments, logger=logger, message_limit=MESSAGE_LIMIT)
    try:
        for text in texts:
            guard.check(text)   # alc.guard.Refused: a program with what alc never writes
            control.add("base", [], text)
    except RuntimeError:
        raise SolveError(errors or ["clingo could not parse the programs"]) from None
    return control, errors


def _ground(control: clingo.Control, parts, errors: list[str], deadline: float | None = None) -> None:
    try:
        ground_within(control, parts, deadline)
    except RuntimeError:
        raise SolveError(errors or ["clingo could not ground the programs"]) from None


def _preferred_models(control: clingo.Control, deadline: float | None = None) -> list[list[clingo.Symbol]]:
    """The shown atoms of the brave consequences of the preferred (optimal, when
    optimising) answer sets: the last model clingo reports; empty if none."""
    found: list[tuple[bool, list[clingo.Symbol]]] = []

    def on_model(model: clingo.Model) -> None:
        found.append((bool(model.cost) and not model.optimality_proven, model.symbols(shown=True)))

    solve_within(control, deadline, on_model=on_model)
    final = [symbols for provisional, symbols in found if not provisional]
    return final[-1:]


def answer_sets(manifest: Manifest, actions: Iterable[tuple[str, int]] = (),
                programs: list[str] | None = None, horizon: int | None = None,
                extra: Iterable[str] = (), deadline: float | None = None) -> tuple[int, list[list[clingo.Symbol]]]:
    """The horizon and the shown atoms of the preferred answer sets of the history
    in ``programs`` (default: the artifact's) with ``actions`` (pairs of ground
    action and step) happening and the ``extra`` programs (e.g. committed facts).
    alc.solve.TimeLimit if ``deadline`` comes first."""
    actions = list(actions)
    horizon = max([horizon or 0] + [step + 1 for _, step in actions])
    texts = (programs or manifest.programs()) + [only_these_actions(actions),
                                                 _readout(manifest, _schema_sorts(manifest)), *extra]
    # Brave consequences of the preferred answer sets: every answer set has a
    # complete state, so a fluent with one polarity here has it in all of them.
    control, errors = _control(["--models=0", "--opt-mode=optN", "--enum-mode=brave"], texts)
    _ground(control, [("base", [])], errors, deadline)
    for t in range(horizon + 1):
        number = [clingo.Number(t)]
        wanted = ("initial", "history", "cardinality", "interface") if t == 0 else \
            ("history", "cardinality", "interface")
        parts = [("step", number)] + [(part, number) for part in wanted if part in manifest.parts]
        if t > 0:
            parts.append((manifest.relevance.part, number))
        _ground(control, parts, errors, deadline)
    models = _preferred_models(control, deadline)
    if models:
        models += _values(control, manifest, models[0], errors, deadline)
    return horizon, models


def from_history(manifest: Manifest, actions: Iterable[tuple[str, int]] = (),
                 programs: list[str] | None = None, horizon: int | None = None,
                 deadline: float | None = None) -> list[Transition]:
    """The transitions of the history up to ``horizon`` with ``actions`` happening
    (see ``answer_sets``), from step 0. alc.solve.TimeLimit if ``deadline`` comes first."""
    horizon, models = answer_sets(manifest, actions, programs, horizon, deadline=deadline)
    if not models:
        raise NoAnswerSet("no answer set executes these actions from the history")
    return [_transition(manifest, models, step) for step in range(horizon)]


INTERFACE = "alc_runtime_interface"
WINDOW, SHOWN = "alc_runtime_window", "alc_runtime_shown"   # the states a transition is read from


def _positive_interface(manifest: Manifest) -> str:
    """holds/2 and occurs/2 from each fluent's and action's predicate, and nothing
    of the compiled interface(t)'s closed worlds (-holds, -occurs: an atom for
    every ground fluent and action that does not hold or occur, persons x tables
    x steps in a large map), which neither the relevance part nor the readout reads."""
    lines = [f"#program {INTERFACE}({STEP})."]
    for predicate in sorted(manifest.signature.fluents.values(), key=lambda p: p.name):
        args = [f"X{i}" for i in range(len(predicate.args))]
        term = f"{predicate.name}({', '.join(args)})" if args else predicate.name
        lines.append(f"holds({term}, {STEP}) :- {HOLDS}{predicate.name}({', '.join(args + [STEP])}).")
    for predicate in sorted(manifest.signature.actions.values(), key=lambda p: p.name):
        args = [f"X{i}" for i in range(len(predicate.args))]
        term = f"{predicate.name}({', '.join(args)})" if args else predicate.name
        lines.append(f"occurs({term}, {STEP}-1) :- {OCCURS}{predicate.name}({', '.join(args + [f'{STEP}-1'])}), "
                     f"{STEP} > 0.")
    return "\n".join(lines) + "\n"


class HistorySession:
    """``from_history`` for a run: one control over the history, grown a step at a
    time, where ``from_history`` grounds the whole history again for each action.

    Made from the history's programs up to its current step; ``transition(action)``
    grounds the next step with the action happening (an ``hpd`` fact of its own
    part) and reads the relevant part of that transition as ``from_history``
    reads it; ``observe(facts)`` adds what was committed about a step already
    ground as constraints (the ``obs`` facts' own constraints are ground with
    their step, before the observation was made), ``obs(f, true, i)`` as
    `:- not alc_holds_f(.., i).`. A history changed otherwise (an action taken
    back, an explanation assumed) needs a new session (``follows``)."""

    def __init__(self, manifest: Manifest, programs: list[str], now: int, records: Iterable = (),
                 assumed: Iterable = (), deadline: float | None = None):
        self.manifest = manifest
        self.now = now
        self.records = list(records)      # what the session knows of the history's records
        self.assumed = list(assumed)
        self._calls = 0
        # A model is copied out without the sorts' members (they come from the
        # relevance control's base, ``_members``); holds/2 is shown only in the
        # window of the transition read (``transition``).
        texts = list(programs) + [_readout(manifest, ()), _positive_interface(manifest)]
        self._programs = list(programs)
        self._relevance: clingo.Control | None = None
        self._relevance_errors: list[str] = []
        self.read_off_states = 0          # transitions whose relevant part came from the states as facts
        self._sort_members: dict[str, frozenset[str]] | None = None
        self.control, self._errors = _control(["--models=0", "--opt-mode=optN", "--enum-mode=brave"], texts)
        _ground(self.control, [("base", [])], self._errors, deadline)
        for t in range(now + 1):
            _ground(self.control, self._parts(t), self._errors, deadline)

    def _parts(self, t: int) -> list:
        """The parts of step ``t``; the relevance part apart (``transition``)."""
        number = [clingo.Number(t)]
        wanted = ("initial", "history", "cardinality") if t == 0 else ("history", "cardinality")
        parts = [("step", number), (INTERFACE, number)]
        return parts + [(part, number) for part in wanted if part in self.manifest.parts]

    def follows(self, records: list, assumed: list, now: int) -> bool:
        """Whether the session is of this history: the records it knows, then only
        commits about steps it has ground (which it takes in)."""
        if assumed != self.assumed or now != self.now or records[:len(self.records)] != self.records:
            return False
        new = records[len(self.records):]
        if any(r.value is None or r.step > self.now for r in new):
            return False
        self.observe(new)
        return True

    def observe(self, records) -> None:
        """Commits (``Record`` with a value) about ground steps, as constraints."""
        lines = []
        for record in records:
            symbol = clingo.parse_term(record.atom)
            held = clingo.Function(HOLDS + symbol.name, list(symbol.arguments) + [clingo.Number(record.step)])
            lines.append(f":- {'not ' if record.value else ''}{held}.")
            self.records.append(record)
        if lines:
            self._add("\n".join(lines) + "\n", [])

    def _add(self, text: str, parts: list, deadline: float | None = None) -> None:
        self._calls += 1
        name = f"alc_runtime_session_{self._calls}"
        guard.check(text)
        self.control.add(name, [], text)
        _ground(self.control, [(name, [])] + parts, self._errors, deadline)

    def transition(self, action: str, deadline: float | None = None) -> Transition:
        """The relevant part of the transition from the current step with ``action``
        happening; the session (and its history) is then at the next step, the
        action recorded. NoAnswerSet if no preferred answer set executes it."""
        step = self.now
        self._add(f"hpd({action}, {step}).\n", self._parts(step + 1), deadline)
        self.now = step + 1
        self.records.append(Record(action, step))
        # Where every preferred answer set has the same two states, the relevant
        # part is read off them as facts (``_relevant_of_states``): the relevance
        # rules ground over what holds, not over every atom that may hold, which at
        # a thousand places made every object a candidate (objects x places). The
        # two states are shown through a predicate and externals of this call's own
        # (a released external is false for good, and an atom defined in one ground
        # call takes no rules in a later one), true only while this call solves.
        at = [clingo.Function(WINDOW, [clingo.Number(self._calls + 1), clingo.Number(t)]) for t in (step, step + 1)]
        shown = f"{SHOWN}_{self._calls + 1}"
        self._add(f"#show {shown}/2.\n" + "".join(f"#external {a}.\n{shown}(F, {t}) :- holds(F, {t}), {a}.\n"
                                                   for t, a in zip((step, step + 1), at)), [], deadline)
        for a in at:
            self.control.assign_external(a, True)
        try:
            models = _preferred_models(self.control, deadline)
            if not models:
                raise NoAnswerSet("no answer set executes these actions from the history")
            brave = {s for s in models[0] if s.name == shown}
            self.control.configuration.solve.enum_mode = "cautious"
            try:
                sure = _preferred_models(self.control, deadline)
            finally:
                self.control.configuration.solve.enum_mode = "brave"
        finally:
            for a in at:
                self.control.release_external(a)
        if brave == {s for s in (sure[0] if sure else ()) if s.name == shown}:
            self.read_off_states += 1
            return self._relevant_of_states(step, models[0], brave, deadline)
        self._add("", [(self.manifest.relevance.part, [clingo.Number(step + 1)])], deadline)
        models = _preferred_models(self.control, deadline) + [self._member_symbols()]
        candidate = f"{CANDIDATE}_{self._calls}"
        facts = "".join(f"{candidate}({s.arguments[0]}, {s.arguments[1]}).\n" for s in models[0]
                        if s.name == self.manifest.relevance.fluent and s.arguments[1] == clingo.Number(step))
        self._add(facts + _value_rules(candidate), [], deadline)
        models += _preferred_models(self.control, deadline)
        return _transition(self.manifest, models, step)

    def _relevance_control(self, deadline: float | None = None) -> clingo.Control:
        """The session's control for relevance over given states: the domain's and
        scenario's base and relevance parts, base ground once."""
        if self._relevance is None:
            wanted = frozenset({"base", self.manifest.relevance.part})
            texts = [_sections(text, wanted) for text in self._programs[:2]]
            self._relevance, self._relevance_errors = _control(["--warn=none"], texts)
            _ground(self._relevance, [("base", [])], self._relevance_errors, deadline)
        return self._relevance

    def _members(self) -> dict[str, frozenset[str]]:
        """The members of the sorts the belief schemas name (base facts)."""
        if self._sort_members is None:
            control = self._relevance_control()
            self._sort_members = {sort: frozenset(str(a.symbol.arguments[0]) for a in
                                                  control.symbolic_atoms.by_signature(sort, 1))
                                  for sort in _schema_sorts(self.manifest)}
        return self._sort_members

    def _member_symbols(self) -> list[clingo.Symbol]:
        """``_members`` as the sort atoms ``_transition`` reads from a model."""
        return [clingo.Function(sort, [clingo.parse_term(m)]) for sort, found in self._members().items()
                for m in sorted(found)]

    def _relevant_of_states(self, step: int, model: list[clingo.Symbol], states: set[clingo.Symbol],
                            deadline: float | None) -> Transition:
        """The transition from ``step`` when the preferred answer sets agree on the
        states at ``step`` and after (``states``, from one preferred answer set's shown
        atoms ``model``): the compiled
        relevance part ground over those states as facts, in a control of the
        session's own with the domain's base ground once. Call n puts its two states
        at steps 2n and 2n+1 there, so that calls never meet."""
        self._relevance_control(deadline)
        before, after = 2 * self._calls, 2 * self._calls + 1
        at = {clingo.Number(step): before, clingo.Number(step + 1): after}
        facts = [f"holds({s.arguments[0]}, {at[s.arguments[1]]})." for s in states]
        occurring = [s.arguments[0] for s in model if s.name == "occurs" and len(s.arguments) == 2
                     and s.arguments[1] == clingo.Number(step)]
        facts += [f"occurs({a}, {before})." for a in occurring] + [f"step({after})."]
        name = f"alc_runtime_states_{self._calls}"
        text = "\n".join(facts) + "\n"
        guard.check(text)
        self._relevance.add(name, [], text)
        _ground(self._relevance, [(name, []), (self.manifest.relevance.part, [clingo.Number(after)])],
                self._relevance_errors, deadline)
        names = self.manifest.relevance
        read = {names.object: set(), names.fluent: set()}
        for signature in read:
            for atom in self._relevance.symbolic_atoms.by_signature(signature, 2):
                if atom.symbol.arguments[1] == clingo.Number(before):
                    read[signature].add(str(atom.symbol.arguments[0]))
        held = {(str(s.arguments[0]), s.arguments[1].number) for s in states}
        fluents = read[names.fluent]
        values = {"before": {f: (f, step) in held for f in fluents}, "after": {f: (f, step + 1) in held for f in fluents}}
        objects = read[names.object]
        members = self._members()
        return Transition(step, tuple(sorted(str(a) for a in occurring)), frozenset(objects), tuple(sorted(fluents)),
                          MappingProxyType(values["before"]), MappingProxyType(values["after"]),
                          MappingProxyType({sort: frozenset(m & objects) for sort, m in members.items()}))


def from_states(manifest: Manifest, before: Iterable[str], actions: Iterable[str],
                after: Iterable[str], step: int = 0, deadline: float | None = None) -> Transition:
    """The relevant part of <s1, actions, s2> for two consistent states given as
    their true basic atoms: the program's ``state(t)`` part completes each one with
    the state constraints, every fluent not derived true being false.
    alc.solve.TimeLimit if ``deadline`` comes first."""
    facts = ["#program base."]
    facts += [f"holds({atom}, {step})." for atom in before]
    facts += [f"holds({atom}, {step + 1})." for atom in after]
    facts += [f"occurs({action}, {step})." for action in actions]
    texts = [manifest.program_text(), "\n".join(facts) + "\n", _readout(manifest, _schema_sorts(manifest)),
             f"#program {CANDIDATE}.\n" + _value_rules(manifest.relevance.fluent)]
    # --models=0 in opt mode runs the search to its end; the last model is optimal.
    control, errors = _control(["--models=0", "--opt-mode=opt"], texts)
    parts = [("base", []), ("state", [clingo.Number(step)]), ("state", [clingo.Number(step + 1)]),
             (manifest.relevance.part, [clingo.Number(step + 1)]), (CANDIDATE, [])]
    if "cardinality" in manifest.parts:
        parts.append(("cardinality", [clingo.Number(0)]))
    _ground(control, parts, errors, deadline)
    last: list[list[clingo.Symbol]] = []
    solve_within(control, deadline,
                 on_model=lambda model: last.__setitem__(slice(None), [model.symbols(shown=True)]))
    if not last:
        raise NoAnswerSet("the states contradict the domain's state constraints or statics")
    return _transition(manifest, last, step)


def _transition(manifest: Manifest, models: list[list[clingo.Symbol]], step: int) -> Transition:
    names = manifest.relevance
    sorts = _schema_sorts(manifest)
    actions, objects, fluents = set(), set(), set()
    members: dict[str, set[str]] = {}
    seen: dict[tuple[str, str], set[bool]] = {}
    for symbols in models:
        for symbol in symbols:
            args = symbol.arguments
            if symbol.name in sorts and len(args) == 1:
                members.setdefault(symbol.name, set()).add(str(args[0]))
                continue
            if len(args) < 2 or args[1].type != clingo.SymbolType.Number or args[1].number != step:
                continue
            if symbol.name == "occurs" and len(args) == 2:   # a static may be occurs/3
                actions.add(str(args[0]))
            elif symbol.name == names.object:
                objects.add(str(args[0]))
            elif symbol.name == names.fluent:
                fluents.add(str(args[0]))
            elif symbol.name == VALUE:
                seen.setdefault((str(args[0]), args[2].name), set()).add(args[3].name == "true")
    values = {"before": {}, "after": {}}
    for (atom, when), found in seen.items():
        values[when][atom] = found.pop() if len(found) == 1 else None
    for atom in fluents:
        for when in values:
            values[when].setdefault(atom, None)
    relevant = {sort: frozenset(m & objects) for sort, m in members.items()}
    return Transition(step, tuple(sorted(actions)), frozenset(objects), tuple(sorted(fluents)),
                      MappingProxyType(values["before"]), MappingProxyType(values["after"]),
                      MappingProxyType(relevant))
