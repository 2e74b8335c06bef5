"""A simulated world: the truth an agent acts in, made of the compiled domain itself.

The true state is a state of the domain (an answer set of its program), so it
obeys every law. ``execute`` applies an action by the domain's own transition:
the whole true state goes in as ``obs(F, true|false, 0)`` for every ground basic
fluent, the action and the exogenous events as ``hpd(A, 0)``, and the state at
step 1 is read off the first answer set. Noise comes from one seed, in separate
streams for motion, sensing, exogenous events and the scene, so that how often
an agent looks never changes what happens in the world.

    SimulatedWorld(manifest, config, seed)   config: a WorldConfig (worldfile.read)
    SimulatedWorld.from_file(manifest, path, seed=None)
    world.execute("move(rob1,a2)") -> Executed      (alc.runtime.interface)
    world.look(["is_open(d2)"])    -> Looked
    world.scene()                  -> Looked
    world.holds(atom), .state, .statics, .step, .time, .trace   (the simulator only)

docs/runtime.md, "The simulated world", says what each noise does exactly.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from dataclasses import dataclass
from pathlib import Path
from types import MappingProxyType
from typing import Sequence

import clingo
import clingo.ast
import numpy as np

from alc import guard
from alc.diagnostics import Diagnostics
from alc.runtime.interface import Executed, Looked
from alc.runtime.manifest import Manifest, load
from alc.runtime.worldfile import Signature, WorldConfig, WorldError, read

MESSAGE_LIMIT = 20
DURATIONS = {"move": 15.0, "pickup": 5.0, "putdown": 5.0, "open": 5.0, "default": 5.0, "look": 1.0}
STREAMS = ("motion", "sensing", "exogenous", "scene")
_HISTORY = ("obs", "hpd", "alc_now")
# the parts of one transition, from a complete state at 0 to the state at 1
TRANSITION = [("base", []), *((part, [clingo.Number(t)]) for part, t in
                                (("initial", 0), ("step", 0), ("history", 0), ("step", 1), ("history", 1)))]
# the parts of a transition from a state given at 0
TRANSITION_STEPS = [("step", [clingo.Number(0)]), ("step", [clingo.Number(1)]), ("history", [clingo.Number(1)])]
# Up to this many ground basic fluent atoms, one control serves every transition,
# an external per atom (the fastest way where they are few: bench/bench_world.py);
# beyond it, at a thousand places, those externals are millions (10 GB at 1,000
# areas), and each transition grounds a control of its own from the state's facts.
EXTERNAL_LIMIT = 200_000


@dataclass(frozen=True, slots=True)
class Happened:
    """One executed agent action, for the trace: what was asked, what took effect
    (None: nothing), why (done; unchanged: it happened but changed nothing;
    failed: a motion error; slipped; impossible in the true state), the events
    that happened with it, and how long it took."""

    step: int
    asked: str
    effect: str | None
    outcome: str
    events: tuple[str, ...]
    seconds: float


class _Messages:
    def __init__(self):
        self.errors: list[str] = []

    def __call__(self, code, message: str) -> None:
        if code in (clingo.MessageCode.RuntimeError, clingo.MessageCode.OperationUndefined):
            self.errors.append(message.strip())


@functools.lru_cache(maxsize=8)
def _statements(text: str) -> tuple:
    """A program's statements, parsed once per text in a process: the worlds of
    many trials over one artifact share them."""
    guard.check(text)   # before clingo's parser, which would read an #include's file
    out: list = []
    clingo.ast.parse_string(text, out.append, message_limit=MESSAGE_LIMIT)
    return tuple(s for s in out if s.ast_type != clingo.ast.ASTType.Comment)


def _fact(statement) -> clingo.Symbol | None:
    """The ground atom of a fact ``name(..).``, else None."""
    if statement.ast_type != clingo.ast.ASTType.Rule or len(statement.body):
        return None
    head = statement.head
    if head.ast_type != clingo.ast.ASTType.Literal or head.sign != clingo.ast.Sign.NoSign:
        return None
    if head.atom.ast_type != clingo.ast.ASTType.SymbolicAtom:
        return None
    try:
        return clingo.parse_term(str(head.atom.symbol))
    except RuntimeError:
        return None


def scenario_observations(manifest: Manifest) -> tuple[list, dict[str, bool]]:
    """The compiled scenario's statements less its history (obs, hpd, alc_now
    facts), and its step-0 observations: atom -> value."""
    if manifest.scenario_program is None:
        return [], {}
    kept, observed = [], {}
    for statement in _statements(manifest.scenario_text()):
        fact = _fact(statement)
        if fact is not None and fact.type == clingo.SymbolType.Function and fact.name in _HISTORY:
            if fact.name == "obs" and len(fact.arguments) == 3 and fact.arguments[2] == clingo.Number(0):
                observed[str(fact.arguments[0])] = fact.arguments[1].name == "true"
            continue
        kept.append(statement)
    return kept, observed


class _Program:
    """The domain's and scenario's statements, parsed once, and the signature."""

    def __init__(self, manifest: Manifest):
        self.signature = Signature.from_manifest(manifest)
        self.domain = _statements(manifest.program_text())
        self.scenario, self.observed = scenario_observations(manifest)

    def control(self, arguments: Sequence[str], extra: str) -> tuple[clingo.Control, _Messages]:
        messages = _Messages()
        control = clingo.Control(list(arguments), logger=messages, message_limit=MESSAGE_LIMIT)
        with clingo.ast.ProgramBuilder(control) as builder:
            for statement in (*self.domain, *self.scenario, *_statements(extra)):
                builder.add(statement)
        return control, messages


def _ground(control: clingo.Control, messages: _Messages, parts) -> None:
    try:
        control.ground(parts)
    except RuntimeError:
        raise WorldError("clingo refused the world's program: " + "; ".join(messages.errors)) from None


def _seeds(seed: int | np.random.SeedSequence) -> dict[str, np.random.Generator]:
    """One generator per stream, the children ``SeedSequence.spawn`` would give
    first, made without spawning so that a sequence passed twice gives the same."""
    root = seed if isinstance(seed, np.random.SeedSequence) else np.random.SeedSequence(int(seed))
    return {name: np.random.Generator(np.random.PCG64(np.random.SeedSequence(
        root.entropy, spawn_key=(*root.spawn_key, i), pool_size=root.pool_size)))
        for i, name in enumerate(STREAMS)}


class SimulatedWorld:
    """The world of a compiled domain, with noise from one seed (an int or a
    ``numpy.random.SeedSequence``). It implements ``alc.runtime.interface.World``."""

    # From the same seed, the same calls get the same answers: a resumed run asks
    # the calls its journal records again (alc.runtime.run).
    replayable = True

    def __init__(self, manifest: Manifest | str | Path, config: WorldConfig | None = None,
                 seed: int | np.random.SeedSequence = 0):
        self.manifest = manifest if isinstance(manifest, Manifest) else load(manifest)
        self.config = config or WorldConfig()
        self._program = _Program(self.manifest)
        self._rng = _seeds(seed)
        self._step, self._time, self._trace = 0, 0.0, []
        self._noise: dict[str, tuple[float, float, float]] = {}
        self._fluents, self._statics = self._initial_state()
        self._control = None
        self._neighbours = {}
        for atom in self._statics:
            symbol = clingo.parse_term(atom)
            if symbol.name == "connected" and len(symbol.arguments) == 2:
                self._neighbours.setdefault(str(symbol.arguments[0]), []).append(str(symbol.arguments[1]))

    @classmethod
    def from_file(cls, manifest: Manifest | str | Path, path: str | Path,
                  seed: int | np.random.SeedSequence | None = None) -> "SimulatedWorld":
        """A world from a world file checked against the manifest's signature;
        ``seed`` wins over the file's, and 0 is taken when neither gives one.
        Raises ``WorldError`` (with located diagnostics) for a bad file."""
        manifest = manifest if isinstance(manifest, Manifest) else load(manifest)
        config = read(path, Signature.from_manifest(manifest))
        chosen = seed if seed is not None else config.seed if config.seed is not None else 0
        return cls(manifest, config, chosen)

    # --- the simulator's own view, for traces and tests
    @property
    def state(self) -> frozenset[str]:
        """The true fluent atoms, basic and defined."""
        return self._fluents

    @property
    def statics(self) -> frozenset[str]:
        """The true static atoms of the world."""
        return self._statics

    @property
    def step(self) -> int:
        """The number of agent actions executed so far."""
        return self._step

    @property
    def time(self) -> float:
        """The simulated time so far: executed actions and looks."""
        return self._time

    @property
    def trace(self) -> tuple[Happened, ...]:
        return tuple(self._trace)

    def holds(self, atom: str) -> bool:
        """Whether a ground fluent or static atom is true in the world now."""
        atom = self._atom(atom, ("basic", "defined", "static"))
        return atom in self._fluents or atom in self._statics

    def successor(self, state: frozenset[str], actions: Sequence[str] = ()) -> frozenset[str] | None:
        """The state after ``actions`` happen together in ``state`` (the true fluent
        atoms, basic and defined, of a state of this domain), by the domain's own
        transition; with no actions, the state itself if the domain accepts it.
        None where the actions cannot happen or the state is no state. The world's
        own state is left as it is: an agent's model of the world asks this."""
        saved = self._fluents
        self._fluents = frozenset(state)
        try:
            return self._solve([self._atom(a, ("agent", "exogenous")) for a in actions])
        finally:
            self._fluents = saved

    @property
    def basic_atoms(self) -> frozenset[str]:
        """Every ground basic fluent atom of the domain."""
        self._transitions()
        return frozenset(self._externals)

    # --- the World interface
    def execute(self, action: str) -> Executed:
        """Attempt a ground agent action: it may fail (no effect), slip (end at a
        neighbour of its target), or be impossible in the true state (no effect);
        the exogenous events of this step happen with it where they can."""
        action = self._atom(action, ("agent",))
        name = action.split("(", 1)[0]
        outcome_draw, choice_draw = self._rng["motion"].random(2)
        events = self._events()
        p_fail, p_slip = self._motion(name)
        applied, after_events = self._apply_events(events)
        state, effect, outcome = after_events, None, "failed"
        if outcome_draw >= p_fail:
            chosen, outcome = action, "done"
            if outcome_draw < p_fail + p_slip:
                slips = [a for a in self._slips(action) if self._solve(applied + [a]) is not None]
                if slips:
                    chosen, outcome = slips[int(choice_draw * len(slips))], "slipped"
            after = self._solve(applied + [chosen])
            if after is None:
                outcome = "impossible"
            else:
                state, effect = after, chosen
                if after == after_events:
                    outcome = "unchanged"           # it happened; no causal law's condition held
        self._fluents = state
        seconds = self._duration(name)
        self._trace.append(Happened(self._step, action, effect, outcome, tuple(applied), seconds))
        self._step += 1
        self._time += seconds
        return Executed(action, seconds)

    def look(self, atoms: Sequence[str]) -> Looked:
        """Look once for each atom: seen with p(seen | true) if it holds, with
        p(seen | false) if not, from the sensing stream, one draw per atom."""
        seen, seconds = {}, self._duration("look")
        for atom in dict.fromkeys(self._atom(a, ("basic", "defined", "static")) for a in atoms):
            seen[atom] = self._sense(atom, self._rng["sensing"])
            seconds += self._sensing(atom)[2]
        self._time += seconds
        return Looked(MappingProxyType(seen), seconds)

    def scene(self) -> Looked:
        """The atoms of every scene entry whose condition holds now, each reported
        with the sensing noise from the scene stream; it takes no time."""
        shown: dict[str, None] = {}
        for entry in self.config.scene:
            if all(self.holds(atom) == positive for atom, positive in entry.when):
                shown.update(dict.fromkeys(entry.atoms))
        return Looked(MappingProxyType({atom: self._sense(atom, self._rng["scene"]) for atom in shown}), 0.0)

    # --- noise and time
    def _sense(self, atom: str, rng: np.random.Generator) -> bool:
        p_true, p_false, _ = self._sensing(atom)
        draw = rng.random()
        return bool(draw < (p_true if atom in self._fluents or atom in self._statics else p_false))

    def _sensing(self, atom: str) -> tuple[float, float, float]:
        name = atom.split("(", 1)[0]
        if name not in self._noise:
            self._noise[name] = self._sensing_of(name)
        return self._noise[name]

    def _sensing_of(self, name: str) -> tuple[float, float, float]:
        calibrated = self._calibrated(name)
        given = self.config.sensing.get(name)
        default = self.config.sensing.get("default")
        values = []
        for key, fallback in zip(("p_seen_if_true", "p_seen_if_false", "seconds"), (*calibrated, 0.0)):
            value = getattr(given, key) if given else None
            if value is None and default is not None:
                value = getattr(default, key)
            values.append(fallback if value is None else value)
        return values[0], values[1], values[2]

    def _calibrated(self, name: str) -> tuple[float, float]:
        """The manifest's observation model of a fluent or static: the calibration's
        entry for it, else its defaults (the schemas' families carry the same)."""
        return self.manifest.observation(name)

    def _motion(self, name: str) -> tuple[float, float]:
        given, default = self.config.motion.get(name), self.config.motion.get("default")
        p_fail = given.p_fail if given and given.p_fail is not None else \
            default.p_fail if default and default.p_fail is not None else None
        if p_fail is None:       # every agent action has a schema
            p_fail = 1.0 - self.manifest.schemas[name].p_success if name in self.manifest.schemas else 0.0
        p_slip = given.p_slip if given and given.p_slip is not None else \
            default.p_slip if default and default.p_slip is not None else 0.0
        return p_fail, p_slip

    def _duration(self, name: str) -> float:
        durations = self.config.durations
        if name in durations:
            return durations[name]
        if name in DURATIONS and name != "default":
            return DURATIONS[name]
        return durations.get("default", DURATIONS["default"])

    def _events(self) -> list[str]:
        """The exogenous events of this step: scheduled ones, and each rated one
        with its probability (one draw per rated event per step, whatever happens)."""
        events = []
        for entry in self.config.exogenous:
            if entry.rate is not None:
                if self._rng["exogenous"].random() < entry.rate:
                    events.append(entry.action)
            elif self._step in entry.at:
                events.append(entry.action)
        return list(dict.fromkeys(events))

    def _slips(self, action: str) -> list[str]:
        symbol = clingo.parse_term(action)
        if not symbol.arguments:
            return []
        target = str(symbol.arguments[-1])
        return [str(clingo.Function(symbol.name, [*symbol.arguments[:-1], clingo.parse_term(place)]))
                for place in sorted(self._neighbours.get(target, [])) if place != target]

    # --- the transition
    def _apply_events(self, events: list[str]) -> tuple[list[str], frozenset[str]]:
        """The events that can happen together in the true state, kept in order,
        and the state after them alone."""
        applied: list[str] = []
        state = self._fluents
        for event in events:
            after = self._solve(applied + [event])
            if after is not None:
                applied.append(event)
                state = after
        return applied, state

    def _atom(self, text: str, kinds: tuple[str, ...]) -> str:
        try:
            symbol = clingo.parse_term(text)
        except RuntimeError:
            raise WorldError(f"`{text}` is not a ground atom") from None
        sig = self._program.signature
        if symbol.type != clingo.SymbolType.Function or symbol.negative:
            raise WorldError(f"`{text}` is not a ground {' or '.join(kinds)} atom of the domain")
        kind, sorts = sig.kind(symbol.name), sig.args(symbol.name)
        if kind not in kinds or sorts is None or len(sorts) != len(symbol.arguments) or any(
                str(a) not in sig.members.get(s, ()) for a, s in zip(symbol.arguments, sorts)):
            raise WorldError(f"`{text}` is not a ground {' or '.join(kinds)} atom of the domain")
        return str(symbol)

    def _initial_state(self) -> tuple[frozenset[str], frozenset[str]]:
        """The scenario's step-0 observations, overridden atom by atom by the world
        file's, with its statics, completed to the first preferred answer set."""
        observed = {**self._program.observed, **self.config.initial}
        state = self._complete(observed, self.config.statics)
        if state is not None:
            return state
        found = Diagnostics()
        for atom, value in sorted(self.config.initial.items()):
            if self._complete({atom: value}, self.config.statics) is None:
                found.report("inconsistent-initial-state", self.config.where.get(atom),
                             f"`{'' if value else '-'}{atom}` contradicts the domain (with the world's statics)")
        if not found.items:
            found.report("inconsistent-initial-state", self.config.spans.get(("initial",)),
                         "the scenario's initial observations, with the world's [initial] literals and "
                         "statics, have no answer set of the domain",
                         "a literal that contradicts a scenario observation of another atom (a thing "
                         "moved elsewhere) needs that observation set false too")
        sources = {self.config.path: self.config.text} if self.config.path else {}
        raise WorldError("the world's initial state contradicts the domain", found.items, sources)

    def _complete(self, observed: dict[str, bool], statics: Sequence[str]):
        """The first optimal answer set (fewest CR applications, defaults kept) of
        the domain with these step-0 observations and statics: (fluents, statics)."""
        facts = "".join(f"obs({atom}, {'true' if value else 'false'}, 0).\n" for atom, value in sorted(observed.items()))
        facts += "".join(f"{atom}.\n" for atom in statics)
        control, messages = self._program.control(["--opt-mode=opt"], "#program base.\n" + facts)
        _ground(control, messages, TRANSITION[:4] + [("cardinality", [clingo.Number(0)])])
        best: list = []
        control.solve(on_model=lambda model: best.__setitem__(slice(None), model.symbols(atoms=True)))
        if not best:
            return None
        statics = self._program.signature.statics
        return self._read(best, 0), frozenset(str(s) for s in best if s.name in statics and not s.negative
                                               and len(s.arguments) == len(statics[s.name]))

    def _read(self, symbols, step: int) -> frozenset[str]:
        out = set()
        step_symbol = clingo.Number(step)
        for symbol in symbols:
            if symbol.negative or not symbol.name.startswith("alc_holds_") or not symbol.arguments:
                continue
            if symbol.arguments[-1] != step_symbol:
                continue
            name = symbol.name[len("alc_holds_"):]
            if name in self._program.signature.fluents:
                out.add(str(clingo.Function(name, symbol.arguments[:-1])))
        return frozenset(out)

    def _transitions(self):
        """The one control all transitions use, grounded once: base, step(0),
        step(1) and history(1), with the true basic atoms at step 0 and the
        actions at 0 as externals. The state goes in as ``alc_holds_f(.., 0)``
        directly, not as observations through initial(0): its uniqueness rules,
        ground over an external per possible observation, are ground for every
        pair of places per thing (1.9 s against 0.7 s at 100 areas)."""
        if self._control is not None:
            return self._control
        lines = ["#program base.",
                 "#external alc_world_holds(F) : fluent(basic, F).",
                 "#external hpd(A, 0) : action(K, A).", self._transition_rules]
        control, messages = self._program.control(["--models=1"], "\n".join(lines) + "\n")
        # fluent/2 and action/2 are in signature (manifest 1.5), in base before.
        signature = [("signature", [])] if "signature" in self.manifest.parts else []
        _ground(control, messages, [("base", [])] + signature + TRANSITION_STEPS)
        self._control = control
        self._externals = {str(a.symbol.arguments[1]): clingo.Function("alc_world_holds", [a.symbol.arguments[1]])
                           for a in control.symbolic_atoms.by_signature("fluent", 2)
                           if a.symbol.arguments[0].name == "basic"}
        self._assigned: frozenset[str] | None = None
        return control

    @functools.cached_property
    def _transition_rules(self) -> str:
        """The rules of a transition from the state ``alc_world_holds(F)`` and the
        statics ``alc_world_static(S)``: the state's basic atoms at step 0, nothing
        else at 0, the world's statics exactly (made once: the statics do not change)."""
        sig = self._program.signature
        lines = []
        for name, (kind, args) in sorted(sig.fluents.items()):
            if kind != "basic":
                continue
            variables = ", ".join(f"X{i}" for i in range(len(args)))
            term, with_step = (f"{name}({variables})", f"{variables}, 0") if args else (name, "0")
            lines.append(f"alc_holds_{name}({with_step}) :- alc_world_holds({term}).")
            # a law deriving a basic atom the state does not have is a contradiction
            lines.append(f":- alc_holds_{name}({with_step}), not alc_world_holds({term}).")
        lines += [f"alc_world_static({atom})." for atom in sorted(self._statics)]
        for name, args in sorted(sig.statics.items()):
            term = f"{name}({', '.join(f'X{i}' for i in range(len(args)))})" if args else name
            lines.append(f":- {term}, not alc_world_static({term}).")
            lines.append(f":- alc_world_static({term}), not {term}.")
        lines += [f"#show alc_holds_{name}/{len(args) + 1}." for name, (_, args) in sorted(sig.fluents.items())]
        return "\n".join(lines)

    @functools.cached_property
    def _ground_basic_atoms(self) -> int:
        """How many ground basic fluent atoms the domain has (by its sorts)."""
        sig = self._program.signature
        return sum(math.prod(len(sig.members.get(sort, ())) for sort in args)
                   for kind, args in sig.fluents.values() if kind == "basic")

    def _model_of_facts(self, actions: list[str]) -> list[clingo.Symbol] | None:
        """``_model`` for a domain with too many ground basic atoms for an external
        each: a new control a transition, the state and the actions as facts. Its
        grounding follows the state (what holds, not what might), so it grows with
        the things of the world, not with things times places."""
        facts = [f"alc_world_holds({atom})." for atom in sorted(self._fluents)
                 if atom.split("(", 1)[0] in self._basic_names]
        facts += [f"hpd({action}, 0)." for action in actions]
        text = "\n".join(["#program base.", self._transition_rules, *facts]) + "\n"
        control, messages = self._program.control(["--models=1"], text)
        _ground(control, messages, [("base", [])] + TRANSITION_STEPS)
        found: list = []
        result = control.solve(on_model=lambda model: found.extend(model.symbols(shown=True)))
        return found if result.satisfiable else None

    @functools.cached_property
    def _basic_names(self) -> frozenset[str]:
        return frozenset(name for name, (kind, _) in self._program.signature.fluents.items() if kind == "basic")

    def _solve(self, actions: list[str]) -> frozenset[str] | None:
        """The state after ``actions`` happen together in the true state, or None
        when they cannot (an executability condition fails)."""
        found = self._model(actions)
        return None if found is None else self._read(found, 1)

    def _model(self, actions: list[str]) -> list[clingo.Symbol] | None:
        """The shown atoms of the first answer set in which ``actions`` happen in
        the true state, or None."""
        if self._ground_basic_atoms > EXTERNAL_LIMIT:
            return self._model_of_facts(actions)
        control = self._transitions()
        if self._assigned != self._fluents:
            changed = self._externals if self._assigned is None else self._assigned ^ self._fluents
            for atom in changed:
                if atom in self._externals:
                    control.assign_external(self._externals[atom], atom in self._fluents)
            self._assigned = self._fluents
        # an external assigned false cannot be assumed true: assign, solve, reset
        happened = [clingo.Function("hpd", [clingo.parse_term(action), clingo.Number(0)]) for action in actions]
        if any(control.symbolic_atoms[symbol] is None for symbol in happened):
            return None
        found: list = []
        for symbol in happened:
            control.assign_external(symbol, True)
        try:
            result = control.solve(on_model=lambda model: found.extend(model.symbols(shown=True)))
        finally:
            for symbol in happened:
                control.assign_external(symbol, False)
        return found if result.satisfiable else None

    def __getstate__(self):
        # clingo's control and AST, and the read-only mappings, do not pickle:
        # keep the manifest's path and plain dicts, and rebuild the rest on load
        state = {k: v for k, v in self.__dict__.items() if k not in ("_control", "_externals", "_assigned", "_program")}
        state["manifest"] = self.manifest.path
        state["config"] = {f.name: dict(v) if isinstance(v, MappingProxyType) else v
                           for f in dataclasses.fields(self.config) if (v := getattr(self.config, f.name)) is not None}
        return state

    def __setstate__(self, state):
        self.__dict__.update(state)
        self.manifest = load(state["manifest"])
        self.config = WorldConfig(**{k: MappingProxyType(v) if isinstance(v, dict) else v
                                     for k, v in state["config"].items()})
        self._program = _Program(self.manifest)
        self._control = None
