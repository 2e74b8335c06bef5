"""W3xx and W401-W403: what clingo finds in the states of a domain.

One probe per context, a context being the domain with its own objects, or with
the objects and static facts of one scenario beside it (scenarios that add
nothing are the same context). The probe is the compiled domain program, less
the transitions, which step(0) never uses, with ``base``, ``step(0)`` and
``initial(0)`` grounded (the initial state, where awareness leaves every basic
fluent free, so its answer sets are every state the laws allow), and a few rules
that name what is asked; after a first solve for a reference state, clingo
enumerates brave consequences (what holds in some answer set), of the questions
and, apart, of whether each fluent differs from the reference (``probe``):

- no answer set at all: no state satisfies the state constraints (W302); the
  fewest laws to drop are found with each law made droppable, as alc/relax.py
  does for scenarios;
- an action that an executability condition blocks in every answer set: no
  state lets it happen (W301);
- every instance of a basic fluent keeping the value it has in a first answer
  set, the reference state, in every answer set (W303);
- a default in force (its body holds, no exception, not defeated) in none (W401);
- an exception that may hold where its default's body does, in none (W402);
- an exogenous action with a causal law that fires while its head is false, in
  none (W403);
- two causal laws of one action that fire together in no state (W201 dropped).

A rule is reported only if it holds in every context where the sorts involved
have objects, and in at least one: a domain whose objects come from its
scenarios (blocks) is judged by them, and not at all if it has none.
"""

from __future__ import annotations

import multiprocessing
import os
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass, field, fields, replace
from functools import partial

import clingo

from alc import ast, guard
from alc.check import Model, check
from alc.diagnostics import Diagnostics
from alc.emit import domain_text
from alc.lower import (HOLDS, Lowered, Vocabulary, conditions, framing, indexed_atom, instance_term,
                       instance_variables, lower_domain, lower_scenario, quote, relax_laws, term_text,
                       vocabulary)
from alc.names import STEP
from alc.partition import Partition
from alc.signature import BASIC, EXOGENOUS, Signature
from alc import stop
from alc.errors import SolveError
from alc.solve import MESSAGE_LIMIT, ClingoMessages, TimeLimit, ground_within, solve_within

from alc.lint.shape import Conflict, report_conflict
from alc.lint.usage import mentions

CONTEXT_ITEMS = (ast.ObjectDecl, ast.StateConstraint, ast.Default, ast.CrRule, ast.Preference)
RELAXED = ("statics", "restore_static", "constraints", "denials", "restore_initial")


@dataclass
class Context:
    label: str
    model: Model


@dataclass
class Probe:
    context: Context | None
    consistent: bool
    executable: set[str] = field(default_factory=set)
    changes: set[str] = field(default_factory=set)
    reference: dict[str, tuple[str, bool]] = field(default_factory=dict)   # fluent -> (instance, value)
    varies: set[str] = field(default_factory=set)
    bodies: set[str] = field(default_factory=set)
    applies: set[str] = field(default_factory=set)
    exceptions: set[tuple[str, int]] = field(default_factory=set)
    conflicts: set[int] = field(default_factory=set)
    culprits: list[ast.Span] = field(default_factory=list)


FINDINGS = tuple(f.name for f in fields(Probe) if f.name not in ("context", "consistent", "culprits"))


class ProbeError(SolveError):
    """clingo (or alc.guard) refused lint's probe program: its messages."""


def contexts(domain: ast.Document, model: Model, scenarios) -> list[Context]:
    """The domain alone, then the domain with each scenario's objects and static
    facts (once per distinct set, and only if they check without errors)."""
    found = [Context("the domain's own objects", model)]
    seen = {()}
    for document in scenarios:
        items = tuple(i for i in document.items if isinstance(i, CONTEXT_ITEMS))
        key = tuple(quote(document.text, i.span) for i in items)
        if key in seen:
            continue
        seen.add(key)
        diagnostics = Diagnostics()
        combined = check(domain, ast.Document(document.path, document.text, items), diagnostics)
        if not diagnostics.has_errors:
            name = ast.file_name(document.path)
            found.append(Context(f"the objects of {name}", combined))
    return found


# --- the probe program --------------------------------------------------------

def _rules(blocks) -> str:
    return "".join(rule + "\n" for block in blocks for rule in block.rules)


def _initial_state(model: Model, framed: bool = True) -> Lowered:
    """The lowered domain without its transitions (causal laws, executability
    conditions, inertia and what stops it, happenings, occurs/2): each of their rules carries t > 0,
    so step(0) derives nothing from them, but gringo still pays for every rule it
    is given, about a quarter of the probe's grounding at 10,000 laws. Nor the
    rules of the parts the probe does not ground (STEPS), which clingo would parse
    for nothing: the interface, the history's checks, planning and diagnosis. Nor
    the declarations `fluent(K, F)` and `action(K, A)`, an atom for every ground
    fluent and action, which no rule of the probe reads (each fluent and action
    has a predicate of its own). Nor the rules that read observations, of which a
    context has none, nor the agent actions that the planning choice leaves out
    (``never``). (``known_false`` stays: beside its rules over observations, it
    has the falsity a keyed uniqueness law derives at step 0, which the defaults
    and CR rules on the initial state read.) ``framed``: whether the lowering may
    represent falsity by absence, as it would for the whole domain (a part is
    lowered as its domain is, see ``parts``)."""
    return replace(lower_domain(model, framed=framed), causal_laws=[], impossibles=[], inertia=[], happened=[],
                   observed=[],
                   occurs_interface=[], frame=[], holds_interface=[], reality=[], explained=[],
                   exogenous=[], agent_choices=[], exogenous_choices=[], minimize=[], heuristics=[],
                   declarations=[], never=[])


def _program(model: Model, lowered, extra: str, scenario: Lowered | None = None) -> str:
    """The probe's program: the domain's ``lowered`` rules, the context's
    scenario's objects, statics and initial-state rules (``scenario``, lowered
    here if not given), and the rules ``extra`` in a part of their own."""
    parts = [domain_text(model, lowered)]
    if model.has_scenario:
        scenario = scenario or lower_scenario(model)
        parts.append("#program base.\n" + _rules(scenario.sorts + scenario.statics + scenario.restore_static))
        parts.append(f"#program initial({STEP}).\n" + _rules(scenario.restore_initial))
    if extra:
        parts.append("#program alc_lint.\n" + extra)
    return "\n".join(parts)


def _condition(condition, words: Vocabulary) -> str:
    """A condition on the state at step 0, fluents written as the compiled program writes them."""
    return conditions((condition,), "0", words)[0]


def _declared(predicate, args: list[str]) -> list[str]:
    """The sorts an action's declaration gives these arguments, as guards: what
    `action(K, a(..))` says, without a literal that scans every ground action
    (once per rule: quadratic in the size of the domain)."""
    return [f"{sort}({arg})" for sort, arg in zip(predicate.args, args)]


def _declared_action(model: Model, action: ast.Atom) -> list[str]:
    return _declared(model.signature.predicates[action.name], [term_text(a) for a in action.args])


def _blocked(action: str, args: list[str]) -> str:
    """That an executability condition of the action alone holds at step 0: a
    predicate per action, as the compiled program has (alc.lower.Vocabulary),
    since every question about an action consults it."""
    return indexed_atom("alc_lint_blocked_", action, args, "0")


def _blocked_action(action: ast.Atom) -> str:
    return _blocked(action.name, [term_text(a) for a in action.args])


def _guards(sorts, names=None) -> list[str]:
    return [f"{sort}({name})" for name, ss in sorts for sort in ss if names is None or name in names]


def _questions(model: Model, conflicts: list[tuple[int, Conflict]]) -> str:
    """The rules that name what is asked, on the state at step 0. An action is
    executable where no executability condition of it alone blocks it; an
    exogenous action changes something where one of its causal laws fires while
    its head is false."""
    words = vocabulary(model)
    lines = ["#external alc_lint_reference."]
    for predicate in model.signature.actions():
        variables = [f"X{i}" for i in range(1, len(predicate.args) + 1)]
        lines.append(f"alc_lint_can({predicate.name}) :- "
                     + ", ".join(_declared(predicate, variables) + [f"not {_blocked(predicate.name, variables)}"])
                     + ".")
    for checked in model.impossibles:
        node = checked.node
        if len(node.actions) != 1:
            continue  # a concurrent executability condition never blocks a lone action
        body = [_condition(c, words) for c in node.body] + _guards(checked.sorts)
        lines.append(_blocked_action(node.actions[0]) + (f" :- {', '.join(body)}." if body else "."))
    exogenous = {p.name for p in model.signature.actions() if p.kind == EXOGENOUS}
    for checked in model.causal_laws:
        node = checked.node
        if node.action.name not in exogenous:
            continue
        flipped = ast.Literal(node.head.span, node.head.atom, not node.head.negated)
        body = _declared_action(model, node.action) + [_condition(flipped, words)]
        body += [_condition(c, words) for c in node.body] + _guards(checked.sorts)
        lines.append(f"alc_lint_changes({node.action.name}) :- {', '.join(dict.fromkeys(body))}, "
                     f"not {_blocked_action(node.action)}.")
    for checked in model.defaults:
        node = checked.node
        instance, name = instance_term(node), node.name.name
        lines.append(f"alc_lint_body({name}) :- alc_body({instance}).")
        lines.append(f"alc_lint_applies({name}) :- alc_body({instance}), not alc_ab({instance}), "
                     f"not alc_appl({instance}).")
        inner = set(instance_variables(node))
        for k, literal in enumerate(node.unless):
            flipped = ast.Literal(literal.span, literal.atom, not literal.negated)
            complement = _condition(flipped, words if node.initially else Vocabulary(frozenset()))
            extra = {v.name for v in ast.variables(literal)} - inner
            guards = _guards(checked.sorts, extra)
            lines.append(f"alc_lint_exception({name}, {k}) :- "
                         + ", ".join([f"alc_body({instance})", f"not {complement}", *guards]) + ".")
    for index, conflict in conflicts:
        body = _declared_action(model, conflict.action) + [_condition(c, words) for c in conflict.body]
        body += _guards(conflict.sorts) + [f"not {_blocked_action(conflict.action)}"]
        lines.append(f"alc_lint_conflict({index}) :- {', '.join(dict.fromkeys(body))}.")
    lines.append("#external alc_lint_questions.")
    lines.append("#show.")
    # The reference state (the first solve only): every basic fluent's value, in
    # the form of the facts that the next part reads (``_differs``).
    for predicate in _basic(model):
        now, ref = _reference_atoms(predicate)
        lines.append(f"#show {ref(1)} : {now}, alc_lint_reference.")
        lines.append(f"#show {ref(0)} : -{now}, alc_lint_reference.")
    for name, arity in SHOWN:
        # The questions (the second solve only). Brave consequences come at least
        # one new atom per model: ask for as many as possible in each.
        variables = ", ".join(f"X{i}" for i in range(arity))
        lines.append(f"#show {name}({variables}) : {name}({variables}), alc_lint_questions.")
        lines.append(f"#heuristic {name}({variables}) : alc_lint_questions. [1, true]")
    return "\n".join(lines) + "\n"


def _basic(model: Model) -> list:
    return [p for p in model.signature.fluents() if p.kind == BASIC]


def _reference_atoms(predicate):
    """A basic fluent's atom at step 0, and its reference fact for a value (1 or
    0): a predicate per fluent, `alc_lint_ref_f(X.., V)`, so that each rule on
    the reference scans its own fluent's facts only."""
    variables = [f"X{i}" for i in range(1, len(predicate.args) + 1)]
    ref = lambda value: indexed_atom(REFERENCE, predicate.name, variables, str(value))  # noqa: E731
    return indexed_atom(HOLDS, predicate.name, variables, "0"), ref


def _differs(model: Model) -> str:
    """The rules that hold of a basic fluent's name in the states where some
    instance of it has the other value than in the reference state, whose facts
    (the symbols the first solve shows) ``probe`` adds through clingo's backend.

    The brave enumeration that answers them stops when no state adds a name, and
    it takes as many models as the solver needs to find them all: left to itself
    it stays near the reference state (201 models at 10,000 laws). A heuristic
    that makes every fluent false in the reference true where it can finds them
    in one."""
    lines = ["#external alc_lint_varies."]
    for predicate in _basic(model):
        now, ref = _reference_atoms(predicate)
        name = predicate.name
        lines.append(f"alc_lint_differs({name}) :- {ref(1)}, -{now}.")
        lines.append(f"alc_lint_differs({name}) :- {ref(0)}, {now}.")
        lines.append(f"#heuristic {now} : {ref(0)}, alc_lint_varies. [2, true]")
    lines.append("#show alc_lint_differs(N) : alc_lint_differs(N), alc_lint_varies.")
    return "\n".join(lines) + "\n"


REFERENCE = "alc_lint_ref_"
SHOWN = (("alc_lint_can", 1), ("alc_lint_changes", 1),
         ("alc_lint_body", 1), ("alc_lint_applies", 1), ("alc_lint_exception", 2),
         ("alc_lint_conflict", 1))


def _control(arguments: list[str], text: str, parts,
             deadline: float | None = None) -> tuple[clingo.Control, ClingoMessages]:
    messages = ClingoMessages()
    try:
        guard.check(text)
    except guard.Refused as refused:   # lint reports its probe's failure, and goes on
        raise ProbeError([f"alc refused the probe program: it holds {refused}"]) from None
    control = clingo.Control(arguments, logger=messages, message_limit=MESSAGE_LIMIT)
    try:
        control.add("base", [], text)
        ground_within(control, parts, deadline)
    except RuntimeError:
        raise ProbeError(messages.errors) from None
    return control, messages


# Not interface(0): the questions and the reference read each fluent's predicate, and
# holds/2 and -holds/2 of every fluent instance would be atoms for nothing. Not
# history(0): a context holds no observations or happenings (CONTEXT_ITEMS).
STEPS = [("base", []), ("step", [clingo.Number(0)]), ("initial", [clingo.Number(0)])]


class _Clock:
    """Laps of wall time into a dict, if there is one."""

    def __init__(self, into: dict[str, float] | None):
        self.into, self.mark = into, time.perf_counter()

    def lap(self, name: str) -> None:
        now = time.perf_counter()
        if self.into is not None:
            self.into[name] = self.into.get(name, 0.0) + now - self.mark
        self.mark = now


def probe(context: Context, conflicts: list[Conflict], timing: dict[str, float] | None = None,
          deadline: float | None = None) -> Probe:
    """The context's probe, one part of the domain at a time (``parts``): the
    parts share no fluent, static, action or default, so a state of the whole is
    a state of each, and what some state allows in one part some state of the
    whole allows. Where there are several parts and several cores, the parts are
    probed in worker processes (``_probe_all``). ``timing``, if given, receives
    the seconds of the stages, each summed over the parts, and of the whole
    probe ("probe: in all"). ``deadline``: alc.solve.TimeLimit when it comes first."""
    started = time.perf_counter()
    cut = parts(context.model, conflicts)
    laps = {"probe: parts": time.perf_counter() - started}
    found = _probe_all(cut, laps, deadline)
    laps["probe: in all"] = time.perf_counter() - started
    if timing is not None:
        for name, seconds in laps.items():
            timing[name] = timing.get(name, 0.0) + seconds
    if not all(p.consistent for p in found):
        culprits = sorted({s for p in found for s in p.culprits}, key=lambda s: (s.path, s.line, s.column))
        return Probe(context, False, culprits=culprits)
    result = Probe(context, True)
    for p in found:   # the parts' names are apart: their findings add up
        for name in FINDINGS:
            getattr(result, name).update(getattr(p, name))
    return result


# The parts that forked workers probe, by index: set in the parent before the
# fork, so that the workers receive them with its memory and not through pickling.
_PARTS: list = []


def workers(tasks: int) -> int:
    """How many processes probe ``tasks`` parts: one per core this process may
    run on, at most one per part; one (no worker at all) where there is one part,
    where processes cannot be forked safely (only Linux is assumed to, and only
    from a process with one thread, but for alc.stop's watcher: a lock another
    thread holds would stay held in the child), or in a daemonic process, which
    may not have children (the language server lints in one)."""
    if (tasks < 2 or not sys.platform.startswith("linux") or multiprocessing.current_process().daemon
            or not stop.alone()):
        return 1
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)
    return max(1, min(cores, tasks))


def _probe_all(cut, timing: dict[str, float], deadline: float | None = None) -> list[Probe]:
    """Every part's probe, in order. A worker that dies (killed for its memory,
    say) breaks the pool, and the parts are then probed in this process."""
    global _PARTS
    count = workers(len(cut))
    results = None
    if count > 1:
        _PARTS = cut
        pool = ProcessPoolExecutor(count, mp_context=multiprocessing.get_context("fork"))
        # The heaviest parts first, so that no worker is left with one at the end
        # while the others wait (results are put back in the parts' order).
        order = sorted(range(len(cut)), key=lambda k: -_weight(cut[k][0]))
        try:
            by_part = dict(zip(order, pool.map(partial(_probe_task, deadline=deadline), order)))
            results = [by_part[k] for k in range(len(cut))]
        except BrokenProcessPool:
            results = None
        finally:
            pool.shutdown(cancel_futures=True)   # on Ctrl-C, no part waiting is started
            _PARTS = []
    if results is None:
        results = [_probe_task(k, cut, deadline) for k in range(len(cut))]
    found = []
    for outcome, laps in results:
        for name, seconds in laps.items():
            timing[name] = timing.get(name, 0.0) + seconds
        if isinstance(outcome, (ProbeError, TimeLimit)):
            raise outcome
        found.append(outcome)
    return found


def _weight(model: Model) -> int:
    """A part's ground size, roughly: the instances of its fluents, actions and
    statics over their sorts' members, and its laws. At 10,000 laws, a part of 315
    laws over 557 objects took 0.19 s to probe, and parts of 380 over 100 objects
    0.05 to 0.09 s."""
    sig = model.signature
    atoms = 0
    for predicate in sig.predicates.values():
        count = 1
        for sort in predicate.args:
            count *= max(1, len(sig.members(sort)))
        atoms += count
    return atoms + len(model.constraints) + len(model.causal_laws) + len(model.impossibles) + len(model.statics)


def _probe_task(index: int, cut=None,
                deadline: float | None = None) -> tuple[Probe | ProbeError | TimeLimit, dict[str, float]]:
    """One part's probe and its timing; clingo's refusal, or the time limit, is
    returned, not raised, to cross from a worker process whole."""
    model, questions, framed = (cut if cut is not None else _PARTS)[index]
    laps: dict[str, float] = {}
    try:
        return _probe_part(model, questions, framed, _Clock(laps), deadline), laps
    except (ProbeError, TimeLimit) as error:
        return error, laps


def _probe_part(model: Model, conflicts: list[tuple[int, Conflict]], framed: bool, clock: _Clock,
                deadline: float | None = None) -> Probe:
    """Three solves of one part's probe program: one state, for reference;
    the brave consequences of the questions; and, apart, those of whether each
    basic fluent differs from the reference in some state (asked together, the
    heuristics of the two pulled against each other: 348 models at 10,000 laws,
    against five and one apart). Questions are asked per name (not per ground
    instance), so that few models answer them all. Externals choose what each
    solve shows. The result's context is left for ``probe`` to set."""
    text = _program(model, _initial_state(model, framed), _questions(model, conflicts))
    clock.lap("probe: lower and render")
    control, messages = _control(["--models=1", "--heuristic=Domain"], text, STEPS + [("alc_lint", [])], deadline)
    clock.lap("probe: ground")
    reference_flag = clingo.Function("alc_lint_reference")
    found: list[list[clingo.Symbol]] = []

    def on_model(m: clingo.Model) -> None:
        found[:] = [list(m.symbols(shown=True))]

    try:
        control.assign_external(reference_flag, True)
        solve_within(control, deadline, on_model=on_model)
        clock.lap("probe: solve, reference")
        if not found:
            return Probe(None, False, culprits=_culprits(model, framed, deadline))
        reference = found[0]   # the first solve shows only the reference state
        with control.backend() as backend:   # facts, without a text to write and parse
            for symbol in reference:
                backend.add_rule([backend.add_atom(symbol)])
        control.add("alc_lint_ref", [], _differs(model))
        ground_within(control, [("alc_lint_ref", [])], deadline)
        clock.lap("probe: ground the reference")
        control.assign_external(reference_flag, False)
        control.configuration.solve.enum_mode = "brave"
        control.configuration.solve.models = "0"
        answers = []
        for flag in ("alc_lint_questions", "alc_lint_varies"):
            control.assign_external(clingo.Function(flag), True)
            found.clear()
            solve_within(control, deadline, on_model=on_model)
            control.assign_external(clingo.Function(flag), False)
            answers += found[0] if found else []
            clock.lap(f"probe: solve, brave ({flag[len('alc_lint_'):]})")
    except RuntimeError:
        raise ProbeError(messages.errors) from None
    result = Probe(None, True)
    for symbol in reference:
        name = symbol.name[len(REFERENCE):]
        if name not in result.reference:
            *args, value = symbol.arguments
            instance = f"{name}({','.join(str(a) for a in args)})" if args else name
            result.reference[name] = (instance, value.number == 1)
    for symbol in answers:
        name, args = symbol.name, symbol.arguments
        if name == "alc_lint_can":
            result.executable.add(args[0].name)
        elif name == "alc_lint_changes":
            result.changes.add(args[0].name)
        elif name == "alc_lint_differs":
            result.varies.add(args[0].name)
        elif name == "alc_lint_body":
            result.bodies.add(args[0].name)
        elif name == "alc_lint_applies":
            result.applies.add(args[0].name)
        elif name == "alc_lint_exception":
            result.exceptions.add((args[0].name, args[1].number))
        elif name == "alc_lint_conflict":
            result.conflicts.add(args[0].number)
    return result


# --- the parts of a domain ----------------------------------------------------

LAWS = tuple(f.name for f in fields(Model) if f.name not in ("signature", "documents"))  # its statements
RULE = "rule "        # a default's or CR rule's name, apart from the predicates' names
PART_SIZE = 500       # laws and predicates per part, at least (but for the last)


def parts(model: Model, conflicts: list[Conflict]) -> list[tuple[Model, list[tuple[int, Conflict]], bool]]:
    """The model cut into parts that share no static, fluent, action or default
    name, each with its conflicts (by their index in ``conflicts``): the
    components of the graph in which a law joins every name it mentions, packed
    in order into parts of at least PART_SIZE laws and predicates. A part has the
    sorts and objects its predicates and laws range over (``_signature``).

    Each part is lowered as the whole domain is (the third of each triple): a
    loop of negated fluents anywhere keeps the textbook lowering for every part
    (``alc.lower.framing``), since the two lowerings differ on the initial state
    where a CR rule leaves a fluent unknown.

    Most of what parts gain is that they can run in parallel; in one process
    the probe of the 27 parts of 10,000 generated laws took about 10% less than
    the probe of the whole (its solves shrink, its grounding does not)."""
    sig = model.signature
    joined = Partition(sig.predicates)
    find = joined.root
    named = {}
    for group in LAWS:
        for checked in getattr(model, group):
            names = _names(checked.node)
            named[id(checked)] = names
            joined.join(sorted(names) or [""])
    home = {key: find(min(names, default="")) for key, names in named.items()}   # each law's component
    # Components in the order of their first predicate's declaration.
    order: dict[str, int] = {}
    for name in list(sig.predicates) + [""]:
        order.setdefault(find(name), len(order))
    size: dict[str, int] = {}
    for component in [find(name) for name in sig.predicates] + list(home.values()):
        size[component] = size.get(component, 0) + 1
    part_of, count, filled = {}, 0, 0
    for component in sorted(size, key=lambda c: order.get(c, len(order))):
        part_of[component] = count
        filled += size[component]
        if filled >= PART_SIZE:
            count, filled = count + 1, 0
    total = max(part_of.values(), default=0) + 1
    if total == 1:
        return [(model, list(enumerate(conflicts)), True)]
    framed = framing(model) is not None
    laws = [{group: [] for group in LAWS} for _ in range(total)]
    for group in LAWS:
        for checked in getattr(model, group):
            laws[part_of[home[id(checked)]]][group].append(checked)
    predicates: list[dict] = [{} for _ in range(total)]
    for name, predicate in sig.predicates.items():
        predicates[part_of[find(name)]][name] = predicate
    mine: list[list] = [[] for _ in range(total)]
    for index, conflict in enumerate(conflicts):
        mine[part_of[find(conflict.action.name)]].append((index, conflict))
    # Of a document's statements, lowering reads only the object declarations
    # (the laws come from the model): each part scanning all of them cost more
    # than lowering its own laws.
    documents = [replace(d, items=tuple(i for i in d.items if isinstance(i, ast.ObjectDecl)))
                 for d in model.documents]
    return [(replace(model, signature=_signature(sig, predicates[k], laws[k], named), documents=documents,
                     **laws[k]), mine[k], framed)
            for k in range(total)]


def _signature(sig: Signature, predicates: dict, laws: dict, named: dict[int, set[str]]) -> Signature:
    """The signature of a part: its predicates, and the sorts (with their
    objects) that their arguments and the laws' variables range over, with
    every subsort of these. A part's program grounds no sort it does not use."""
    used = {s for p in predicates.values() for s in p.args}
    for group in laws.values():
        for checked in group:
            used.update(s for _, sorts in checked.sorts for s in sorts)
            used.update(n for n in named[id(checked)] if n in sig.sorts)
    kept = set().union(*(sig.descendants(s) for s in used)) & set(sig.sorts)
    sorts = {n: replace(s, parents=tuple(p for p in s.parents if p in kept))
             for n, s in sig.sorts.items() if n in kept}
    constants = {n: c for n, c in sig.constants.items() if c.sort in kept}
    return Signature(sorts, constants, predicates)


def _names(node) -> set[str]:
    """The names of statics, fluents and actions a statement mentions
    (``alc.lint.usage.mentions``), and of the defaults and CR rules it names
    (``RULE`` before each)."""
    names = {atom.name for _, atom in mentions(node)}
    if isinstance(node, (ast.CrRule, ast.Default)):
        names.add(RULE + node.name.name)
    elif isinstance(node, ast.Preference):
        names.update((RULE + node.preferred.name, RULE + node.over.name))
    return names


def _culprits(model: Model, framed: bool = True, deadline: float | None = None) -> list[ast.Span]:
    """The fewest laws (state constraints, `false if`, statics, defaults) whose
    removal lets some state satisfy the rest."""
    spans: dict[str, ast.Span] = {}
    relaxed = relax_laws(_initial_state(model, framed), RELAXED, spans)
    scenario = relax_laws(lower_scenario(model), ("statics", "restore_static", "restore_initial"), spans) \
        if model.has_scenario else None
    text = _program(model, relaxed, "", scenario)
    control, messages = _control(["--opt-mode=opt", "--models=0"], text, STEPS, deadline)
    best: list[list[clingo.Symbol]] = []
    solve_within(control, deadline, on_model=lambda m: best.__setitem__(slice(None), [list(m.symbols(atoms=True))]))
    if not best:
        return []
    keys = sorted(str(a.arguments[0]) for a in best[0] if a.name == "alc_off")
    return sorted({spans[k] for k in keys if k in spans}, key=lambda s: (s.path, s.line, s.column))


# --- from probes to diagnostics -----------------------------------------------

def _inhabited(model: Model, sorts) -> bool:
    return all(model.signature.members(sort) for sort in sorts)


def check_states(domain: ast.Document, model: Model, scenarios, conflicts: list[Conflict],
                 diagnostics: Diagnostics, deadline: float | None = None) -> None:
    """W201 (confirmation), W301-W303 and W401-W403 for a checked domain;
    alc.solve.TimeLimit if ``deadline`` comes first."""
    probes = [probe(c, conflicts, deadline=deadline) for c in contexts(domain, model, scenarios)]
    reported: set[ast.Span] = set()
    for p in probes:
        if p.consistent:
            continue
        where = p.context.label
        spans = [s for s in p.culprits if s not in reported] if p.culprits else []
        if not p.culprits:
            first = next((c.node.span for c in model.constraints + model.denials + model.statics), None)
            diagnostics.report("unsatisfiable-state-constraints", first,
                               f"no state satisfies the laws of the domain with {where}")
        for span in spans:
            reported.add(span)
            others = [f"line {s.line}" for s in p.culprits if s != span]
            diagnostics.report("unsatisfiable-state-constraints", span,
                               f"no state satisfies the laws of the domain with {where}; without this law "
                               + (f"(and the one(s) at {', '.join(others)}) " if others else "")
                               + "some state does",
                               help="the laws exclude each other: weaken one, or give it a condition")
    good = [p for p in probes if p.consistent]
    if not good:
        return
    sig = model.signature
    for predicate in sig.predicates.values():
        relevant = [p for p in good if _inhabited(p.context.model, predicate.args)]
        if not relevant:
            continue
        name = predicate.name
        if predicate.is_action and not any(name in p.executable for p in relevant):
            diagnostics.report("never-executable-action", predicate.span,
                               f"`{name}` can never happen: in every state of {_labels(relevant)}, "
                               "one of its executability conditions forbids it",
                               help="check the conditions of its `impossible` laws against the state constraints")
        elif predicate.kind == EXOGENOUS and any(name in p.executable for p in relevant) \
                and not any(name in p.changes for p in relevant) \
                and any(c.node.action.name == name for c in model.causal_laws):
            diagnostics.report("unobservable-exogenous-action", predicate.span,
                               f"no observation could reveal `{name}`: wherever it can happen, "
                               "it changes no fluent",
                               help="its causal laws only cause what already holds: check their conditions")
        elif predicate.kind == BASIC:
            fixed = [p for p in relevant if name in p.reference]
            if fixed and not any(name in p.varies for p in fixed):
                example, value = fixed[0].reference[name]
                diagnostics.report("fixed-basic-fluent", predicate.span,
                                   f"the state constraints fix every instance of `{name}` in every state of "
                                   f"{_labels(fixed)} (e.g. `{example}` is always {str(value).lower()}): "
                                   "it is not free to change",
                                   help="make it a static or a defined fluent, or weaken the constraints that fix it")
    for checked in model.defaults:
        node = checked.node
        names = set(instance_variables(node))
        relevant = [p for p in good if _inhabited(p.context.model, [s for v, ss in checked.sorts
                                                                    if v in names for s in ss])]
        if not relevant:
            continue
        name = node.name.name
        if not any(name in p.applies for p in relevant):
            diagnostics.report("inapplicable-default", node.name.span,
                               f"the default `{name}` can never apply: in no state of {_labels(relevant)} "
                               "does its body hold with no exception or preferred default defeating it",
                               help="check its body, its exceptions and the preferences over it")
            continue
        bodies = [p for p in relevant if name in p.bodies]
        for k, literal in enumerate(node.unless):
            if bodies and not any((name, k) in p.exceptions for p in bodies):
                diagnostics.report("unobservable-exception", literal.span,
                                   f"this exception can never defeat `{name}`: wherever its body holds, "
                                   "the complement of the exception is known",
                                   help="drop the exception, or check what it tests")
    for index, conflict in enumerate(conflicts):
        relevant = [p for p in good if _inhabited(p.context.model, [s for _, ss in conflict.sorts for s in ss])]
        if not relevant or any(index in p.conflicts for p in relevant):
            report_conflict(conflict, diagnostics)


def _labels(probes) -> str:
    labels = [p.context.label for p in probes]
    return labels[0] if len(labels) == 1 else ", ".join(labels[:-1]) + " and " + labels[-1]
