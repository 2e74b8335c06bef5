"""Checked model to ASP rules: the Gelfond-Kahl translation of AL.

Lowering builds ``Block``s: the rules one AL statement becomes, with the statement's
span, grouped by program part. Templates only lay them out. The step is written
``alc_t`` inside ``#program step(alc_t).`` (``alc.names.STEP``, so that an object
may be named `t`); the part is grounded for t = 0, 1, 2, ..., and every rule of a
transition carries ``alc_t > 0`` so that step(0) holds only the initial state.

Fluents and actions are written as a predicate each (see ``Vocabulary``), and the
standard axioms (awareness, inertia, closed worlds, the history) are instantiated
once per fluent and action from its declaration; ``holds/2`` and ``occurs/2``,
the program's interface, are derived from those predicates.
"""

from __future__ import annotations

import re

from dataclasses import dataclass, field

from alc import ast
from alc.check import Checked, Guard, Model, functional_fluents
from alc.names import AWARE, HOLDS, KNOWN, MOVED, NEVER, OCCURS, SETTLED, STEP, UNIQUE, UNSETTLED  # noqa: F401 (read from here by lint)
from alc.signature import AGENT, DEFINED, STATIC, Predicate

NOW = STEP
BEFORE = f"{STEP}-1"


@dataclass(frozen=True, slots=True)
class Vocabulary:
    """How lowering writes the literals of fluents and actions.

    Indexed, the compiled program's form, a fluent f(X1, .., Xn) at step T is the
    atom ``alc_holds_f(X1, .., Xn, T)`` and an action a is ``alc_occurs_a(X1, .., Xn, T)``.
    gringo finds the atoms that match a body literal by scanning its predicate's
    atoms, never by the function symbol inside an argument: with one ``holds/2``
    for every fluent, each law would scan every ground fluent of the domain, and
    grounding would grow as laws x fluents. Not indexed, they are
    ``holds(f(X1, .., Xn), T)`` and ``occurs(a(..), T)`` as in the textbook: the
    reference the tests compare with, and the form of the ``state(t)`` part,
    whose states come as ``holds`` facts."""

    fluents: frozenset[str]
    indexed: bool = True
    absent: frozenset[str] = frozenset()   # whose negation a law's body reads as `not holds`

    def holds(self, literal: ast.Literal, step: str) -> str:
        sign = "-" if literal.negated else ""
        if self.indexed:
            return sign + indexed_atom(HOLDS, literal.atom.name, [term_text(a) for a in literal.atom.args], step)
        return f"{sign}holds({term_text(literal.atom)}, {step})"

    def occurs(self, atom: ast.Atom, step: str) -> str:
        if self.indexed:
            return indexed_atom(OCCURS, atom.name, [term_text(a) for a in atom.args], step)
        return f"occurs({term_text(atom)}, {step})"


def indexed_atom(prefix: str, name: str, args: list[str], step: str) -> str:
    """The predicate of one fluent (prefix HOLDS), action (OCCURS) or uniqueness
    law (UNIQUE, named by its number): its arguments, then the step."""
    return f"{prefix}{name}({', '.join([*args, step])})"


@dataclass(frozen=True, slots=True)
class Block:
    """The rules lowered from one AL statement (``span`` is None for generated ones);
    ``also``: the spans of other statements the rules come from as well, which a
    relaxation drops them with (a keyed uniqueness law's alc_moved rule from a
    causal law)."""

    span: ast.Span | None
    source: str
    rules: tuple[str, ...]
    also: tuple[ast.Span, ...] = ()


@dataclass
class Lowered:
    """The domain-specific rules, by program part; the standard axioms live in the
    template, written once over holds/2 when ``indexed`` is off, and instantiated
    per fluent and action here when it is on (the fields from ``closed_world`` on)."""

    sorts: list[Block] = field(default_factory=list)
    declarations: list[Block] = field(default_factory=list)
    statics: list[Block] = field(default_factory=list)
    static_closure: list[Block] = field(default_factory=list)
    constraints: list[Block] = field(default_factory=list)
    causal_laws: list[Block] = field(default_factory=list)
    impossibles: list[Block] = field(default_factory=list)
    restore_static: list[Block] = field(default_factory=list)    # base: defaults, CR rules, denials on statics
    restore_initial: list[Block] = field(default_factory=list)   # step(t), t = 0: on the initial state
    denials: list[Block] = field(default_factory=list)           # step(t): `false if` with fluents
    minimize: list[Block] = field(default_factory=list)          # cardinality(t)
    heuristics: list[Block] = field(default_factory=list)        # subset(t)
    # the standard axioms per fluent and action (indexed only), by the template's sections
    indexed: bool = True
    closed_world: list[Block] = field(default_factory=list)      # defined fluents
    observed: list[Block] = field(default_factory=list)          # basic fluents observed at 0
    awareness: list[Block] = field(default_factory=list)         # basic fluents otherwise, at 0
    # initial(t), by uniqueness law (linear only): the other values of an observed
    # one, known false; for a keyed law, the falsity of the other values of the one
    # that holds
    known_false: list[Block] = field(default_factory=list)
    inertia: list[Block] = field(default_factory=list)
    happened: list[Block] = field(default_factory=list)          # hpd(A, I): A occurred at I
    explained: list[Block] = field(default_factory=list)         # expl(A, I): an exogenous action, unrecorded
    holds_interface: list[Block] = field(default_factory=list)   # interface(t): holds/2, -holds/2 from alc_holds_f
    reality: list[Block] = field(default_factory=list)           # observations checked against each fluent
    occurs_interface: list[Block] = field(default_factory=list)  # interface(t): occurs/2, -occurs/2 from alc_occurs_a
    exogenous: list[Block] = field(default_factory=list)         # diagnose(t)
    agent_choices: list[str] = field(default_factory=list)       # elements of the planning choice
    # the same without the preconditions of ``_required``: a relaxation, which may
    # drop the executability condition a precondition comes from, chooses from these
    unconditional_choices: list[str] = field(default_factory=list)
    never: list[Block] = field(default_factory=list)             # base: agent actions no state makes executable
    exogenous_choices: list[str] = field(default_factory=list)   # elements of diagnose_all(t)'s choice
    exogenous_heuristics: list[Block] = field(default_factory=list)  # subset(t): assumed actions false first
    frame: list[Block] = field(default_factory=list)             # step(t): alc_moved of keyed laws
    framed: bool = False                                         # falsity by absence: see ``framing``
    # scenario
    history: list[Block] = field(default_factory=list)
    goals: list[Block] = field(default_factory=list)
    current_step: int = 0


def lower_domain(model: Model, linear_uniqueness: bool = True, indexed: bool = True,
                 framed: bool = True) -> Lowered:
    """The rules of the system description: signature, statics and laws.
    ``linear_uniqueness`` lowers uniqueness laws to a linear encoding with the same
    answer sets (see ``uniqueness``); ``indexed`` gives each fluent and action a
    predicate of its own (see ``Vocabulary``); ``framed``, with both, represents
    falsity by absence where that keeps the answer sets (see ``framing``). All
    off, every law is lowered as the textbook does."""
    sig = model.signature
    unique = uniqueness_laws(model) if linear_uniqueness else {}
    concluding = _concluding(model)
    frame = framing(model, unique, concluding) if framed and linear_uniqueness and indexed else None
    out = Lowered(indexed=indexed, framed=frame is not None)
    text = model.domain.text
    words = vocabulary(model, indexed, out.framed)
    keyed: dict[str, list[tuple[int, Uniqueness]]] = {}
    for number in sorted(frame.keyed if frame else ()):
        keyed.setdefault(unique[number].fluent, []).append((number, unique[number]))
    never = _never_executable(model, words, text) if indexed else {}
    required = _required(model, words) if indexed else {}
    settling = _settling(model, unique) if out.framed else {}
    by_fluent_settled: dict[str, list[tuple[int, Uniqueness]]] = {}
    for number, law in sorted(settling.items()):
        by_fluent_settled.setdefault(law.fluent, []).append((number, law))
    for blocks in never.values():
        out.never.extend(blocks)
    for name in sorted(sig.sorts):
        sort = sig.sorts[name]
        rules = []
        if sort.range is not None:
            rules.append(f"{name}({sort.range[0]}..{sort.range[1]}).")
        for parent in sort.parents:
            rules.append(f"{parent}(X) :- {name}(X).")
        if rules:
            out.sorts.append(Block(sort.span, quote(text, sort.span), tuple(rules)))
    out.sorts.extend(_objects(model.domain, model))
    for predicate in sig.predicates.values():
        if predicate.kind == STATIC:
            continue
        family = "fluent" if predicate.is_fluent else "action"
        term, guards = _schema(predicate)
        rule = f"{family}({predicate.kind}, {term})" + (f" :- {', '.join(guards)}." if guards else ".")
        out.declarations.append(Block(predicate.span, quote(text, predicate.span), (rule,)))
        if indexed:
            _axioms(predicate, quote(text, predicate.span), out, keyed.get(predicate.name, ()), words, sig,
                    predicate.name in never, required.get(predicate.name, ()),
                    by_fluent_settled.get(predicate.name, ()))
    out.statics.extend(_statics(model, model.domain, words))
    _restorable(model, model.domain, out, words)
    for name in sorted(_closed_statics(model, model.domain.path)):
        predicate = sig.predicates[name]
        term, guards = _schema(predicate)
        body = ", ".join(guards + [f"not {term}"])
        out.static_closure.append(Block(None, f"closed world for the static {name}",
                                        (f"-{term} :- {body}.",)))
    for number, checked in enumerate(model.constraints):
        node = checked.node
        law = unique.get(number)
        if law is not None:
            is_keyed = frame is not None and number in frame.keyed
            settled = _settled(law, number) if number in settling else None
            out.constraints.append(Block(node.span, quote(text, node.span),
                                         _unique_rules(law, number, words, sig, is_keyed, settled=settled)))
            known = _observed_elsewhere(law, words) if settled is None else _settled_rule(law, number, words)
            if is_keyed:
                # At step 0 falsity is an atom: a keyed law derives it there as an
                # unkeyed one does, for a value that awareness leaves alone (a
                # default or CR rule's) beside the one that holds, which the
                # defaults and CR rules on the initial state may read.
                known += _unique_rules(law, number, words, sig, falsity_at=f"{NOW} = 0", settled=settled)
                out.frame.extend(Block(node.span, quote(text, node.span), (rule,), (source.node.span,))
                                 for source, rule in _moved_rules(law, number, model, words, concluding))
            out.known_false.append(Block(node.span, quote(text, node.span), known))
            continue
        if out.framed and node.head.negated:
            out.constraints.append(_falsity_block(checked, text, words, sig))
            continue
        out.constraints.append(constraint_block(checked, text, words, sig))
    for item in functional_fluents(model):
        out.constraints.append(Block(item.span, quote(text, item.span), (_some_value(item, words, sig),)))
    if settling:
        out.known_false[:0] = _known_closure(model, unique, words)
    for checked in model.causal_laws:
        node = checked.node
        body = [words.occurs(node.action, BEFORE)] + conditions(node.body, BEFORE, words, words.absent)
        out.causal_laws.append(_block(checked, text, _rule(
            words.holds(node.head, NOW), body + [f"{NOW} > 0"],
            _safe_guards(checked, node.body, words.absent, sig, (node.action,)))))
    for checked in model.impossibles:
        # The textbook's -occurs(a1, I) :- occurs(a2, I), ..., body. as a constraint:
        # the closed world for actions derives -occurs(a1, I) wherever a1 does not
        # occur, so the answer sets are the same, and the solver has fewer rules.
        node = checked.node
        body = [words.occurs(a, BEFORE) for a in node.actions]
        body += conditions(node.body, BEFORE, words, words.absent)
        out.impossibles.append(_block(checked, text, _rule(
            "", body + [f"{NOW} > 0"], _safe_guards(checked, node.body, words.absent, sig, node.actions))))
    return out


def _some_value(item: ast.SignatureDecl, words: Vocabulary, sig) -> str:
    """A functional fluent has a value at every step, for every key (its
    uniqueness law, ``functional_law``, says at most one):
    `:- s1(X1), .., #count { Y : f(X1, .., Y) } = 0.`"""
    sorts = sig.predicates[item.name.name].args[:-1]
    keys = [ast.Variable(item.span, f"X{i}") for i in range(1, len(sorts) + 1)]
    value = ast.Literal(item.span, ast.Atom(item.span, item.name.name, (*keys, ast.Variable(item.span, "Y"))), False)
    guards = [f"{sort}({key.name})" for sort, key in zip(sorts, keys)]
    return f":- {', '.join(guards + [f'#count {{ Y : {words.holds(value, NOW)} }} = 0'])}."


def vocabulary(model: Model, indexed: bool = True, framed: bool = False) -> Vocabulary:
    """How the literals of this model are written. A negated defined fluent in a
    law's body is always `not holds` (its closed world makes the two the same); a
    negated basic fluent too when the program is framed."""
    fluents = model.signature.fluents()
    defined = frozenset(p.name for p in fluents if p.kind == DEFINED)
    absent = frozenset(p.name for p in fluents) if framed else defined
    return Vocabulary(frozenset(p.name for p in fluents), indexed, absent)


def constraint_block(checked: Checked, text: str, words: Vocabulary, sig) -> Block:
    """A state constraint as one rule, as the textbook lowers it (a uniqueness
    law too, which ``lower_domain`` encodes linearly instead)."""
    node = checked.node
    return _block(checked, text, _rule(
        words.holds(node.head, NOW), conditions(node.body, NOW, words, words.absent),
        _safe_guards(checked, node.body, words.absent, sig)))


def _falsity_block(checked: Checked, text: str, words: Vocabulary, sig) -> Block:
    """A state constraint with a negative head, framed. After step 0 its falsity
    atom is read only by the fluent's inertia, which needs it where the fluent held
    the step before; that it contradicts the fluent holding is a constraint. At
    step 0, as the textbook lowers it (the defaults and CR rules on the initial
    state may read the atom). In `-has_location(Th, R) if has_location(Th, D),
    door(D), room(R).` that is the difference between a falsity for every room of
    everything that may stand at a door, and one for the rooms it may have been in."""
    node = checked.node
    body = conditions(node.body, NOW, words, words.absent)
    guards = _safe_guards(checked, node.body, words.absent, sig)
    positive = ast.Literal(node.head.span, node.head.atom, False)
    falsity = words.holds(node.head, NOW)
    return Block(node.span, quote(text, node.span), (
        _rule(falsity, body + [f"{NOW} = 0"], guards),
        _rule(falsity, body + [words.holds(positive, BEFORE), f"{NOW} > 0"], guards),
        _rule("", body + [words.holds(positive, NOW), f"{NOW} > 0"], guards)))


def _axioms(predicate: Predicate, source: str, out: Lowered, keyed, words: Vocabulary, sig,
            never: bool = False, required=(), settled=()) -> None:
    """The template's standard axioms, instantiated for one fluent or action. Its
    arguments range over its declared sorts: the guards of its declaration stand
    for `fluent(basic, F)` or `action(K, A)`, whose atoms a rule would scan.
    ``keyed``: the fluent's keyed uniqueness laws (number, law), for its inertia;
    ``never``: the action has instances no state makes executable (``_never_executable``);
    ``required``: the fluents it needs to hold (``_required``); ``settled``: the
    fluent's uniqueness laws (number, law) that settle keys at step 0 (``_settling``)."""
    term, guards = _schema(predicate)
    variables = [f"X{i}" for i in range(1, len(predicate.args) + 1)]
    block = lambda *rules: Block(predicate.span, source, rules)
    if predicate.is_action:
        _action_axioms(predicate, term, guards, indexed_atom(OCCURS, predicate.name, variables, BEFORE), block, out,
                       never, list(required))
    else:
        now, before = (indexed_atom(HOLDS, predicate.name, variables, step) for step in (NOW, BEFORE))
        _fluent_axioms(predicate, term, guards, now, block, out, settled, sig)
        if predicate.kind != DEFINED:
            out.inertia.append(block(*_inertia(predicate, now, before, guards, keyed, out.framed, words, sig)))


def _inertia(predicate: Predicate, now: str, before: str, guards: list[str], keyed, framed: bool,
             words: Vocabulary, sig) -> tuple[str, ...]:
    """Inertia of a basic fluent: its truth and its falsity each hold on unless
    the other is caused. Framed, falsity is absence: a value holds on unless a law
    makes it false or, within a keyed law's sorts, another value is caused for its
    keys. `not alc_moved_N(..) : scope` is a conditional literal over sorts, which
    the grounder settles for each value; `;` separates the body's elements, as a
    condition runs to the next one."""
    if not framed:
        later = ", ".join(guards + [f"{NOW} > 0"])
        return f"{now} :- {before}, not -{now}, {later}.", f"-{now} :- -{before}, not {now}, {later}."
    # The fluent's atom at t-1 ranges over its declared sorts: no guards needed, and
    # a scope's sort literal that the declaration implies is left out. So is the
    # law's narrowing of the keys, which alc_moved_N already carries (``_moved_rules``).
    args = tuple(ast.Variable(predicate.span, f"X{i}") for i in range(1, len(predicate.args) + 1))
    declared = {f"X{i}": (sort,) for i, sort in enumerate(predicate.args, start=1)}
    body = [before, f"not -{now}"]
    for number, law in keyed:
        moved = f"not {_moved(law, number, args)}"
        scope = _value_scope(law, args[law.position], declared, sig)
        body.append(f"{moved} : {', '.join(scope)}" if scope else moved)
    return (f"{now} :- {'; '.join(body + [f'{NOW} > 0'])}.",)


def _action_axioms(predicate: Predicate, term: str, guards: list[str], before: str, block, out: Lowered,
                   never: bool = False, required: list[str] | None = None) -> None:
    """What happened occurred; the action in the choices of planning (agent, without
    the instances no state makes executable where ``never``) or of explanations
    (exogenous, with `expl` where it was not recorded); occurs/2 and its closed
    world from the action's predicate, for the readers of an answer set
    (interface(t))."""
    out.happened.append(block(f"{before} :- hpd({term}, {BEFORE}), {NOW} > 0."))
    later = ", ".join(guards + [f"not {before}", f"{NOW} > 0"])
    out.occurs_interface.append(block(f"occurs({term}, {BEFORE}) :- {before}, {NOW} > 0.",
                                      f"-occurs({term}, {BEFORE}) :- {later}."))
    element = f"{before} : {', '.join(guards)}" if guards else before
    if predicate.kind == AGENT:
        plain = guards + ([f"not {NEVER}{term}"] if never else [])
        conditions = plain + list(dict.fromkeys(required or ()))
        out.agent_choices.append(f"{before} : {', '.join(conditions)}" if conditions else before)
        out.unconditional_choices.append(f"{before} : {', '.join(plain)}" if plain else before)
        return
    out.exogenous_choices.append(element)
    out.explained.append(block(f"expl({term}, {BEFORE}) :- {before}, not hpd({term}, {BEFORE}), {NOW} > 0."))
    applied = f"alc_appl(alc_exogenous({term}, {BEFORE}))"
    out.exogenous.append(block(
        f"{{ {applied} }} :- "
        f"{', '.join(guards + ['alc_now(N)', f'{BEFORE} < N', f'{NOW} > 0', 'not alc_as_recorded'])}.",
        f"{before} :- {applied}."))
    # Over the action's sorts, not action/2, which is in signature (not ground here).
    condition = ", ".join(guards + [f"{NOW} > 0"])
    out.exogenous_heuristics.append(block(f"#heuristic {applied} : {condition}. [1, false]"))


def _fluent_axioms(predicate: Predicate, term: str, guards: list[str], now: str, block,
                   out: Lowered, settled=(), sig=None) -> None:
    """holds/2 and -holds/2 from the fluent's predicate; the closed world of a
    defined fluent; the initial value of a basic one (observed, else aware).
    ``settled``: its uniqueness laws that settle keys at step 0: awareness is
    split by the laws' value sorts, and leaves alone the values of settled keys."""
    false = f"not {now}" if out.framed or predicate.kind == DEFINED else f"-{now}"
    out.reality.append(block(f":- obs({term}, true, {NOW}), {false}.", f":- obs({term}, false, {NOW}), {now}."))
    if predicate.kind == DEFINED:
        # The laws read a defined fluent's falsity as absence (``vocabulary``); only
        # the defaults and CR rules on the initial state read -holds, at step 0.
        out.holds_interface.append(block(f"holds({term}, {NOW}) :- {now}.",
                                         f"-holds({term}, {NOW}) :- {', '.join(guards + [f'not {now}'])}."))
        out.closed_world.append(block(f"-{now} :- {', '.join(guards + [f'not {now}', f'{NOW} = 0'])}."))
        return
    out.holds_interface.append(block(f"holds({term}, {NOW}) :- {now}.", f"-holds({term}, {NOW}) :- -{now}."))
    at0 = ", ".join(guards + [f"{NOW} = 0"])
    out.observed.append(block(f"{now} :- obs({term}, true, {NOW}), {at0}.",
                              f"-{now} :- obs({term}, false, {NOW}), {at0}."))
    unknown = [f"not alc_defaulted({term})", f"not alc_observed({term}, {NOW})", f"{NOW} = 0"]
    aware = f"{now} | -{now} :- "
    if not settled:
        out.awareness.append(block(aware + f"{', '.join(guards + unknown)}."))
        return
    # One rule per law, over the values in its sort, for the keys it leaves
    # unsettled; one for the values in none of the laws' sorts. (A conditional
    # literal `not settled : sort(X)` in one rule would say the same, and grounds
    # hundreds of times slower.)
    variables = [f"X{i}" for i in range(1, len(predicate.args) + 1)]
    rules, outside, covered, domains = [], [], False, []
    for number, law in settled:
        (sort,) = law.sorts
        value = variables[law.position]
        keys = [v for i, v in enumerate(variables) if i != law.position]
        # A law over every value of the declared sort needs no sort literal, and
        # leaves no values outside.
        whole = sig.is_subsort(predicate.args[law.position], sort)
        covered = covered or whole
        within = [] if whole else [f"{sort}({value})"]
        # The keys left unsettled, as atoms of their own that the rule joins first:
        # with `not alc_settled_N(..)` in its body gringo would go through every
        # key and value before the negation ruled most of them out.
        unsettled = indexed_atom(UNSETTLED, str(number), keys, NOW)
        key_guards = [g for i, g in enumerate(guards) if i != law.position]
        settled_atom = indexed_atom(SETTLED, str(number), keys, NOW)
        rules.append(f"{unsettled} :- {', '.join(key_guards + [f'not {settled_atom}', f'{NOW} = 0'])}.")
        domains.append([unsettled, guards[law.position]] + within)
        outside.append(f"not {sort}({value})")
    if not covered:
        domains.append(guards + list(dict.fromkeys(outside)))
    # Each rule's atoms come from a predicate of their own: in the disjunctive rule
    # itself gringo joined the sorts before the keys (9.7 s against 0.2 s at 1,000
    # places, where every key is settled and the join is empty).
    for index, domain in enumerate(domains, start=1):
        within_atom = indexed_atom(AWARE, f"{predicate.name}_{index}", variables, NOW)
        rules.append(f"{within_atom} :- {', '.join(domain + [f'{NOW} = 0'])}.")
        rules.append(aware + ", ".join([within_atom] + unknown) + ".")
    out.awareness.append(block(*rules))


def lower_scenario(model: Model, relaxed: bool = False, indexed: bool = True) -> Lowered:
    """The facts of the history and the goal of a scenario. ``relaxed`` makes each
    observation, happening and goal literal droppable, at a cost (`alc_off/1`): the
    smallest set dropped names what no explanation or plan reconciles. ``indexed``
    must be as the domain was lowered. A goal is checked on complete states, where
    `-f` and "f does not hold" agree in every lowering: a negated fluent in a goal
    is `not holds` (in a framed program -holds is only a falsity a law causes)."""
    out = Lowered(current_step=model.current_step(), indexed=indexed)
    words = vocabulary(model, indexed)
    sig = model.signature
    document = model.documents[-1]
    text = document.text
    out.sorts.extend(_objects(document, model))
    out.statics.extend(_statics(model, document, words))
    _restorable(model, document, out, words)
    for name in sorted(_closed_statics(model, document.path) - _closed_statics(model, model.domain.path)):
        term, guards = _schema(sig.predicates[name])
        body = ", ".join(guards + [f"not {term}"])
        out.static_closure.append(Block(None, f"closed world for the static {name}",
                                        (f"-{term} :- {body}.",)))
    for index, (checked, fact) in enumerate(history_facts(model)):
        block = _block(checked, text, fact)
        out.history.append(relax_block(block, f"record({index})") if relaxed else block)
    parts = []
    for index, checked in enumerate(model.goals, start=1):
        head = f"alc_goal({index}, {NOW})"
        parts.append(head)
        node = checked.node
        if relaxed and not any(ast.variables(c) for c in node.body):
            # A ground goal statement is relaxed literal by literal.
            rules = []
            for position, condition in enumerate(node.body):
                literal = conditions((condition,), NOW, words, words.fluents)[0]
                rules.append(f"alc_goal_part({index}, {position}, {NOW}) :- {literal}.")
                rules.append(f"alc_goal_part({index}, {position}, {NOW}) :- alc_off(goal({index}, {position})).")
                rules.append(f"{{ alc_off(goal({index}, {position})) }}.")
                rules.append(f"#minimize {{ 1@3, goal({index}, {position}) : alc_off(goal({index}, {position})) }}.")
            conjunction = ", ".join(f"alc_goal_part({index}, {p}, {NOW})" for p in range(len(node.body)))
            rules.append(f"{head} :- {conjunction}.")
            out.goals.append(Block(node.span, quote(text, node.span), tuple(rules)))
            continue
        block = _block(checked, text, _rule(head, conditions(node.body, NOW, words, words.fluents),
                                            _safe_guards(checked, node.body, words.fluents, sig)))
        out.goals.append(relax_block(block, f"goal({index})") if relaxed else block)
    if parts:
        out.goals.append(Block(None, "the goal: every goal statement holds",
                               (f"goal({NOW}) :- {', '.join(parts)}.",)))
    return out


def relax_block(block: Block, key: str, *others: str) -> Block:
    """Every rule of the block holds only while `alc_off(key)` is false (and that of
    each of ``others``); switching one on costs one at priority 3, above CR rules
    (priority 1)."""
    keys = (key, *others)
    off = ", ".join(f"not alc_off({k})" for k in keys)
    rules = []
    for rule in block.rules:
        if rule.startswith("#"):
            rules.append(rule)
        elif rule.startswith(":- ") or " :- " in rule:
            rules.append(f"{rule[:-1]}, {off}.")
        else:
            rules.append(f"{rule[:-1]} :- {off}.")
    for k in keys:
        rules.append(f"{{ alc_off({k}) }}.")
        rules.append(f"#minimize {{ 1@3, {k} : alc_off({k}) }}.")
    return Block(block.span, block.source, tuple(rules), block.also)


# The parts with a law's rules: besides the laws' own, what a uniqueness law adds
# (the other values of an observed one at step 0, and a keyed law's alc_moved) and
# what an executability condition on statics adds (alc_never_a), dropped with it.
LAWS = ("constraints", "causal_laws", "impossibles", "denials", "known_false", "frame", "never")


def relax_laws(lowered: Lowered, parts: tuple[str, ...], spans: dict[str, ast.Span]) -> Lowered:
    """The blocks of the given parts of ``lowered`` made droppable, each under a key
    `law(K)` recorded with its span in ``spans`` (shared across calls, so that a
    domain and its scenario number their laws apart): the blocks of one statement,
    in whichever parts, share its key, and a block that comes from others as well
    (``Block.also``) goes with any of them. Generated blocks, with no span, stay as
    they are."""
    from dataclasses import replace

    keys = {span: key for key, span in spans.items()}

    def key(span: ast.Span) -> str:
        if span not in keys:
            keys[span] = f"law({len(spans)})"
            spans[keys[span]] = span
        return keys[span]

    changed = {}
    for name in parts:
        blocks = []
        for block in getattr(lowered, name):
            if block.span is None:
                blocks.append(block)
                continue
            blocks.append(relax_block(block, key(block.span), *map(key, block.also)))
        changed[name] = blocks
    return replace(lowered, **changed)


def relax_domain(lowered: Lowered) -> tuple[Lowered, dict[str, ast.Span]]:
    """The laws made droppable: state constraints, causal laws, executability
    conditions and `false if` constraints on fluents (one on statics alone is
    among the statics' rules, which are not). Returns the new rules and the span
    of each key."""
    from dataclasses import replace

    spans: dict[str, ast.Span] = {}
    # The planning choice's preconditions come from executability conditions that
    # the relaxation may drop (``_required``): with them, a dropped condition would
    # still rule its action out.
    unconditional = replace(lowered, agent_choices=list(lowered.unconditional_choices))
    return relax_laws(unconditional, LAWS, spans), spans


@dataclass(frozen=True, slots=True)
class Uniqueness:
    """A state constraint `-f(.., Y2, ..) if f(.., Y1, ..), Y1 != Y2[, sorts].`: f has
    at most one value at ``position`` among the members of ``sorts``, for each
    value of the other arguments."""

    checked: Checked
    fluent: str
    position: int
    sorts: tuple[str, ...]
    distinct: tuple[str, str]           # Y1, Y2

    @property
    def held(self) -> ast.Literal:
        """The law's body literal of the fluent: `f(.., Y1, ..)`."""
        node = self.checked.node
        return next(c for c in node.body if isinstance(c, ast.Literal) and c.atom.name == self.fluent)


def uniqueness(checked: Checked, sorts: dict) -> Uniqueness | None:
    """Recognise a uniqueness constraint; None for any other law. Sort literals may
    narrow any variable, but Y1 and Y2 must range over the same sorts."""
    node = checked.node
    if not isinstance(node, ast.StateConstraint) or not node.head.negated:
        return None
    atoms = [c for c in node.body if isinstance(c, ast.Literal) and c.atom.name not in sorts]
    comparisons = [c for c in node.body if isinstance(c, ast.Comparison)]
    if len(atoms) != 1 or len(comparisons) != 1 or atoms[0].negated:
        return None
    head, body, test = node.head.atom, atoms[0].atom, comparisons[0]
    if head.name != body.name or len(head.args) != len(body.args) or test.op != "!=":
        return None
    if not all(isinstance(a, ast.Variable) for a in head.args + body.args):
        return None
    differing = [i for i, (h, b) in enumerate(zip(head.args, body.args)) if h.name != b.name]
    if len(differing) != 1:
        return None
    position = differing[0]
    y1, y2 = body.args[position].name, head.args[position].name
    if {test.left.name if isinstance(test.left, ast.Variable) else None,
            test.right.name if isinstance(test.right, ast.Variable) else None} != {y1, y2}:
        return None
    others = {a.name for a in head.args} - {y2}
    if y1 in others or y2 in {a.name for a in body.args}:
        return None
    inferred = dict(checked.sorts)
    if inferred.get(y1) != inferred.get(y2):
        return None
    return Uniqueness(checked, head.name, position, inferred[y1], (y1, y2))


def _unique_rules(unique: Uniqueness, number: int, words: Vocabulary, sig, keyed: bool = False,
                  falsity_at: str | None = None, settled: str | None = None) -> tuple[str, ...]:
    """Linear in the number of values, where the textbook rule is quadratic: the
    fluent has some value here, at most one, and is false at every other. A
    ``keyed`` law leaves the last to absence: the fluent's inertia stops the old
    value instead (``_inertia``), and needs no atom for "some value": its keys
    range over their declared sorts, with a count of the values for each. The
    value a held atom binds ranges over the fluent's declared sort, so a value
    sort that this implies is left out there. ``falsity_at``: only the rules for
    "some value" and "false at every other", under that condition (a keyed law's
    at step 0). ``settled``: the law's `alc_settled_N(..)` atom over its keys
    (``_settling``); at step 0 no value of a settled key is false by an atom."""
    node = unique.checked.node
    y1, y2 = unique.distinct
    head, body = node.head.atom, unique.held
    keys = [a.name for i, a in enumerate(head.args) if i != unique.position]
    if words.indexed:   # a predicate per law, for the reason of Vocabulary
        some = indexed_atom(UNIQUE, str(number), keys, NOW)
    else:
        some = f"alc_unique({number}, ({', '.join(keys)},), {NOW})" if keys else f"alc_unique({number}, {NOW})"
    value = lambda y: [f"{sort}({y})" for sort in unique.sorts]
    declared = {y1: (sig.predicates[unique.fluent].args[unique.position],)}
    bound = _value_scope(unique, ast.Variable(node.span, y1), declared, sig)
    held = words.holds(ast.Literal(body.span, body.atom, False), NOW)
    key_narrowing = _key_narrowing(unique)
    narrowing = conditions(key_narrowing, NOW, words)
    false_elsewhere = words.holds(ast.Literal(head.span, head, False), NOW)
    count = f"#count {{ {y1} : {', '.join([held] + bound)} }} > 1"
    unsettled = [f"not {settled}"] if settled else []
    if falsity_at is not None:
        return (f"{some} :- {', '.join([held] + bound + narrowing + [falsity_at])}.",
                f"-{false_elsewhere} :- "
                f"{', '.join([some] + value(y2) + unsettled + [f'not {false_elsewhere}', falsity_at])}.")
    if keyed:
        sorts = sig.predicates[unique.fluent].args
        narrowed: dict[str, list[str]] = {}   # the sorts the law's narrowing puts each key in
        for sort, term in filter(None, (_sort_literal(c, sig) for c in key_narrowing)):
            if isinstance(term, ast.Variable):
                narrowed.setdefault(term.name, []).append(sort)
        guards = [f"{sorts[i]}({a.name})" for i, a in enumerate(head.args) if i != unique.position
                  and not _implied(sorts[i], a, narrowed, sig)]
        return (f":- {', '.join(guards + narrowing + [count])}.",)
    falsity = [f"-{false_elsewhere} :- {', '.join([some] + value(y2) + [f'not {false_elsewhere}'])}."]
    if words.absent >= {unique.fluent}:
        at0 = [some] + value(y2) + unsettled + [f"not {false_elsewhere}", f"{NOW} = 0"]
        # Framed, the falsity atoms after step 0 are read by inertia alone, which
        # needs them only where the value held the step before: one atom for each
        # value that may have held, not one for every value of every key.
        before = words.holds(ast.Literal(head.span, head, False), BEFORE)
        falsity = [f"-{false_elsewhere} :- {', '.join(at0)}.",
                   f"-{false_elsewhere} :- {', '.join([some, before] + value(y2) + [f'not {false_elsewhere}', f'{NOW} > 0'])}."]
    return (f"{some} :- {', '.join([held] + bound + narrowing)}.", *falsity, f":- {some}, {count}.")


@dataclass(frozen=True, slots=True)
class Framing:
    """How a domain is lowered when falsity is represented by absence. ``keyed``:
    the uniqueness laws (by their number among the state constraints) whose
    falsity atoms are left out, the inertia of an old value being stopped when
    another value is caused instead (``_inertia``)."""

    keyed: frozenset[int]


def uniqueness_laws(model: Model) -> dict[int, Uniqueness]:
    """The state constraints that are uniqueness laws, by their number among the
    state constraints (``uniqueness``), found once per lowering."""
    sorts = model.signature.sorts
    return {n: u for n, c in enumerate(model.constraints) if (u := uniqueness(c, sorts))}


def framing(model: Model, unique: dict[int, Uniqueness] | None = None,
            by_fluent: dict[str, tuple[list[Checked], list[Checked]]] | None = None) -> Framing | None:
    """Whether a fluent literal `-f` may be read as "f does not hold" at every step
    after the first, and which uniqueness laws may be keyed; None where the
    textbook lowering must stay.

    In the textbook lowering a basic fluent is false at t by an atom `-holds(f, t)`
    that inertia or a law derives. Every state of an answer set is complete, so
    its falsity is also the absence of `holds(f, t)`: the program can do without
    the inertia of falsity and the atoms for falsity that only uniqueness derives
    (in the blocks world, half its atoms and most of its search). The two
    programs have the same answer sets unless a fluent's falsity could support
    itself: a state constraint whose head depends, through the state constraints
    of the same step, on a negated basic fluent that depends back on that head
    (`-f if -g.` with `-g if -f.`). The textbook program grounds such a loop in
    nothing; read as absence, it would be a new answer set. A domain with such a
    loop keeps the textbook lowering.

    A uniqueness law on f is keyed when nothing of the same step decides whether
    a value of f is caused: the state constraints that conclude f do not depend
    on f (the law itself narrows its variables by sorts only). Then "another
    value is caused" is known before inertia is, and stopping the old value's
    inertia with it keeps the answer sets (the old and the caused value cannot
    both have held the step before). ``unique`` and ``by_fluent``, the model's
    uniqueness laws and ``_concluding``, are computed here if not given."""
    sig = model.signature
    fluents = {p.name for p in sig.fluents()}
    basic = {p.name for p in sig.fluents() if p.kind != DEFINED}
    unique = uniqueness_laws(model) if unique is None else unique
    depends: dict[str, set[str]] = {}
    negated = []
    for checked in model.constraints:
        head = checked.node.head.atom.name
        for condition in checked.node.body:
            if isinstance(condition, ast.Literal) and condition.atom.name in fluents:
                depends.setdefault(head, set()).add(condition.atom.name)
                if condition.negated and condition.atom.name in basic:
                    negated.append((head, condition.atom.name))
    reach = _reachable(depends)
    if any(head == name or head in reach.get(name, ()) for head, name in negated):
        return None
    keyed = set()
    by_fluent = _concluding(model) if by_fluent is None else by_fluent
    for number, law in unique.items():
        concluding = by_fluent.get(law.fluent, ((), ()))[1]
        read = {name for c in concluding for condition in c.node.body
                if isinstance(condition, ast.Literal) and condition.atom.name in fluents
                for name in ({condition.atom.name} | reach.get(condition.atom.name, set()))}
        if law.fluent not in read:
            keyed.add(number)
    return Framing(frozenset(keyed))


def _concluding(model: Model) -> dict[str, tuple[list[Checked], list[Checked]]]:
    """By fluent, the causal laws and the state constraints with a positive head
    on it: built once per lowering (a scan of the laws per uniqueness law made
    lowering quadratic in the size of the domain)."""
    table: dict[str, tuple[list[Checked], list[Checked]]] = {}
    for index, group in enumerate((model.causal_laws, model.constraints)):
        for checked in group:
            head = checked.node.head
            if not head.negated:
                table.setdefault(head.atom.name, ([], []))[index].append(checked)
    return table


def _reachable(depends: dict[str, set[str]]) -> dict[str, set[str]]:
    """For each name, every name it depends on, directly or not."""
    reach: dict[str, set[str]] = {}
    for start in depends:
        seen, todo = set(), list(depends[start])
        while todo:
            name = todo.pop()
            if name not in seen:
                seen.add(name)
                todo.extend(depends.get(name, ()))
        reach[start] = seen
    return reach


def _moved_rules(unique: Uniqueness, number: int, model: Model, words: Vocabulary,
                 concluding: dict) -> list[tuple[Checked, str]]:
    """For a keyed uniqueness law: `alc_moved_N(K.., t)` when a value of the fluent
    within the law's sorts is caused at t for the keys K, by a causal law or a
    state constraint that concludes it; with the law each rule comes from."""
    sig = model.signature

    def moved(checked: Checked, body: list[str], actions=()) -> str:
        law = checked.node
        scope = _scope(unique, law.head.atom.args, words, dict(checked.sorts), sig)
        return _rule(_moved(unique, number, law.head.atom.args), body + scope + [f"{NOW} > 0"],
                     _safe_guards(checked, law.body, words.absent, sig, actions))

    causal, constraints = concluding.get(unique.fluent, ((), ()))
    rules = [(c, moved(c, [words.occurs(c.node.action, BEFORE)]
                       + conditions(c.node.body, BEFORE, words, words.absent), (c.node.action,))) for c in causal]
    rules += [(c, moved(c, conditions(c.node.body, NOW, words, words.absent))) for c in constraints]
    return rules


def _moved(unique: Uniqueness, number: int, args) -> str:
    """`alc_moved_N` of a keyed law (a predicate per law, for the reason of
    ``Vocabulary``) for the keys among ``args``, the fluent's arguments."""
    keys = [term_text(a) for i, a in enumerate(args) if i != unique.position]
    return indexed_atom(MOVED, str(number), keys, NOW)


def _scope(unique: Uniqueness, args, words: Vocabulary, known: dict, sig) -> list[str]:
    """The conditions under which a value, the fluent's arguments being ``args``,
    falls under a uniqueness law: its value sorts, and the law's narrowing of the
    keys (statics and sorts: see ``framing``). ``known``: the sorts that variables
    are known to have, whose sort literals are left out."""
    head = unique.checked.node.head.atom
    mapping = {a.name: args[i] for i, a in enumerate(head.args) if i != unique.position}
    narrowing = [_substitute(c, mapping) for c in _key_narrowing(unique)]
    narrowing = [c for c in narrowing if not ((literal := _sort_literal(c, sig)) and _implied(*literal, known, sig))]
    return _value_scope(unique, args[unique.position], known, sig) + conditions(narrowing, NOW, words)


def _value_scope(unique: Uniqueness, value, known: dict, sig) -> list[str]:
    """The sort literals of a uniqueness law's value ``value`` that ``known`` does
    not already imply."""
    return [f"{sort}({term_text(value)})" for sort in unique.sorts if not _implied(sort, value, known, sig)]


def _sort_literal(condition, sig) -> tuple[str, object] | None:
    """(sort, term) if ``condition`` is a positive sort literal `s(T)`, else None."""
    atom = getattr(condition, "atom", None)
    if atom is None or condition.negated or atom.name not in sig.sorts or len(atom.args) != 1:
        return None
    return atom.name, atom.args[0]


def _implied(sort: str, term, known: dict, sig) -> bool:
    """Whether a variable ``term`` is known to lie in ``sort``: ``known`` maps
    variable names to sorts (each of which it lies in)."""
    return isinstance(term, ast.Variable) and any(sig.is_subsort(k, sort) for k in known.get(term.name, ()))


def _never_executable(model: Model, words: Vocabulary, text: str) -> dict[str, list[Block]]:
    """By agent action, the rules `alc_never_a(..)` of its executability conditions
    over statics, sorts and comparisons alone (`impossible put(B, B).`): no state
    makes those instances executable, so the planning choice leaves them out, and
    with them every rule instance that would read them. The condition's constraint
    stays, for what the history says happened."""
    sig = model.signature
    found: dict[str, list[Block]] = {}
    for checked, action in _on_one_agent_action(model):
        node = checked.node
        if any(isinstance(c, ast.Literal) and c.atom.name in words.fluents for c in node.body):
            continue
        head = NEVER + (f"{action.name}({', '.join(term_text(a) for a in action.args)})" if action.args
                        else action.name)
        # The action's atom bound its variables in the constraint; here its sorts do.
        sorts = [f"{sort}({term_text(a)})" for sort, a in zip(sig.predicates[action.name].args, action.args)
                 if isinstance(a, ast.Variable)]
        body = list(dict.fromkeys(sorts + conditions(node.body, None, words)))
        found.setdefault(action.name, []).append(_block(checked, text, _rule(
            head, body, _safe_guards(checked, node.body, words.absent, sig, node.actions))))
    return found


def _on_one_agent_action(model: Model):
    """The executability conditions on a single agent action: (checked, its action)."""
    for checked in model.impossibles:
        actions = checked.node.actions
        if len(actions) == 1 and model.signature.predicates[actions[0].name].kind == AGENT:
            yield checked, actions[0]


def _required(model: Model, words: Vocabulary) -> dict[str, list[str]]:
    """By agent action, the fluents that must hold for it to be executable, as
    conditions of the planning choice over its arguments X1..Xn at t-1: from each
    executability condition `impossible a(X..) if -f(Y..)` whose only other
    conditions are sorts that a's declaration implies and whose f reads only a's
    variables (and constants). No answer set has the action where f is false, so
    the condition keeps the answer sets; it lets gringo ground an action only
    where its precondition may hold, and with it the states that only it could
    lead to. Without it every place is a place the robot may be at after one
    step, and grounding grows as the map times the things on it."""
    sig = model.signature
    found: dict[str, list[str]] = {}
    for checked, action in _on_one_agent_action(model):
        node = checked.node
        declared = sig.predicates[action.name].args
        if not all(isinstance(a, ast.Variable) for a in action.args) \
                or len({a.name for a in action.args}) != len(action.args):
            continue
        rename = {a.name: ast.Variable(a.span, f"X{i}") for i, a in enumerate(action.args, start=1)}
        known = {a.name: (sort,) for a, sort in zip(action.args, declared)}
        fluents = [c for c in node.body if isinstance(c, ast.Literal) and c.atom.name in words.fluents]
        others = [c for c in node.body if c not in fluents]
        if len(fluents) != 1 or not fluents[0].negated:
            continue
        if not all((literal := _sort_literal(c, sig)) and _implied(*literal, known, sig) for c in others):
            continue
        if not all(v.name in rename for v in ast.variables(fluents[0])):
            continue
        # The law applies to every instance of the action only where the fluent's
        # argument sorts, and the checker's guards, take in all of the action's: in
        # `impossible go(R, M) if -door_open(M).` with go(robot, place) and
        # door_open(room), a corridor needs no open door.
        fluent_sorts = sig.predicates[fluents[0].atom.name].args
        if not all(not isinstance(arg, ast.Variable) or _implied(sort, arg, known, sig)
                   for arg, sort in zip(fluents[0].atom.args, fluent_sorts)):
            continue
        if not all(isinstance(g.term, ast.Variable) and _implied(g.sort, g.term, known, sig) for g in checked.guards):
            continue
        # The fluent's arguments may narrow a's: in `impossible go(R, P) if -door_open(P).`
        # with door_open over rooms, P is a room, and going to a corridor is executable.
        # The condition would forbid it, so it is taken only where the law's sorts for
        # its variables are those a's declaration implies.
        sorts = dict(checked.sorts)
        if not all(_implied(sort, v, known, sig) for v in ast.variables(fluents[0])
                   for sort in sorts.get(v.name, ())):
            continue
        needed = _substitute(fluents[0], rename)
        needed = ast.Literal(needed.span, needed.atom, False)
        found.setdefault(action.name, []).append(words.holds(needed, BEFORE))
    return found


def _settling(model: Model, unique: dict[int, Uniqueness]) -> dict[int, Uniqueness]:
    """The uniqueness laws that settle keys at step 0 (framed programs): where a
    value of the law's sort is known to hold for some keys (``_known_closure``),
    every other value is false in every answer set, so awareness leaves them
    alone and no atom says they are false. Each value of a thing whose place is
    known would otherwise be an atom that may hold at step 0, carried on by
    inertia to every later step: the map times the things, at every step. Left
    out: laws over more than one value sort, and fluents that a default or CR
    rule, or an exception to an `initially` default, reads at step 0 (it may read
    their falsity as an atom)."""
    read = {literal.atom.name for checked in model.defaults + model.cr_rules if checked.node.initially
            for literal in (*checked.node.body, *getattr(checked.node, "unless", ()))
            if isinstance(literal, ast.Literal)}
    initially = {c.node.name.name for c in model.defaults if c.node.initially}
    read |= {literal.atom.name for checked in model.exceptions if checked.node.instance.name in initially
             for literal in checked.node.body if isinstance(literal, ast.Literal)}
    return {number: law for number, law in unique.items() if len(law.sorts) == 1 and law.fluent not in read}


def _settled(unique: Uniqueness, number: int) -> str:
    """`alc_settled_N(K.., t)` over the law's keys as its head names them."""
    head = unique.checked.node.head.atom
    return indexed_atom(SETTLED, str(number), [term_text(a) for i, a in enumerate(head.args)
                                               if i != unique.position], NOW)


def _settled_rule(unique: Uniqueness, number: int, words: Vocabulary) -> tuple[str, ...]:
    """At step 0, the keys for which a value of the law's sort is known to hold."""
    y1, _ = unique.distinct
    seen = unique.held.atom
    keys = [term_text(a) for i, a in enumerate(seen.args) if i != unique.position]
    body = [f"{KNOWN}({term_text(seen)}, {NOW})"] + [f"{sort}({y1})" for sort in unique.sorts]
    body += conditions(_key_narrowing(unique), NOW, words) + [f"{NOW} = 0"]
    return (f"{indexed_atom(SETTLED, str(number), keys, NOW)} :- {', '.join(body)}.",)


def _known_closure(model: Model, unique: dict[int, Uniqueness], words: Vocabulary) -> list[Block]:
    """`alc_known(F, 0)`: what holds at step 0 in every answer set, as far as the
    observations and the state constraints with a positive head and positive
    fluent conditions tell (a thing seen in an area is in that area's room). The
    observations are constraints of every answer set, and the state constraints
    hold in each; so what they give holds in each. Linear in what is observed."""
    sig = model.signature
    text = model.domain.text
    blocks = [Block(None, "what is known at step 0: observed, or following from what is",
                    (f"{KNOWN}(F, {NOW}) :- obs(F, true, {NOW}), {NOW} = 0.",))]
    for number, checked in enumerate(model.constraints):
        node = checked.node
        if number in unique or node.head.negated:
            continue
        fluents = [c for c in node.body if isinstance(c, ast.Literal) and c.atom.name in words.fluents]
        if not fluents or any(c.negated for c in fluents):
            continue
        others = [c for c in node.body if c not in fluents]
        body = [f"{KNOWN}({term_text(c.atom)}, {NOW})" for c in fluents]
        body += conditions(others, NOW, words, words.absent) + [f"{NOW} = 0"]
        rule = _rule(f"{KNOWN}({term_text(node.head.atom)}, {NOW})", body,
                     _safe_guards(checked, node.body, words.absent, sig))
        blocks.append(_block(checked, text, rule))
    return blocks


def _observed_elsewhere(unique: Uniqueness, words: Vocabulary) -> tuple[str, ...]:
    """At step 0, the values of a uniqueness law's fluent other than an observed
    one: false, and known, so that awareness leaves them alone. The law makes
    them false in every answer set anyway; left to awareness, each would be an atom
    that may hold, carried on by inertia to every later step, and gringo would
    ground the rules that read it at each. The law's body has only the fluent,
    sort literals and the comparison (``uniqueness``), so this is over facts."""
    y1, y2 = unique.distinct
    head, seen = unique.checked.node.head.atom, unique.held.atom
    values = [f"{sort}({y})" for y in (y1, y2) for sort in unique.sorts]
    body = ", ".join([f"obs({term_text(seen)}, true, {NOW})"] + values
                     + conditions(_key_narrowing(unique), NOW, words) + [f"{y1} != {y2}", f"{NOW} = 0"])
    false = words.holds(ast.Literal(head.span, head, False), NOW)
    return (f"alc_observed({term_text(head)}, {NOW}) :- {body}.", f"-{false} :- {body}.")


def _key_narrowing(unique: Uniqueness) -> list[ast.Literal]:
    """The sort literals of a uniqueness law over its keys alone (those over the
    values are ``unique.sorts``)."""
    node = unique.checked.node
    keys = {a.name for i, a in enumerate(node.head.atom.args) if i != unique.position}
    return [c for c in node.body if isinstance(c, ast.Literal) and c.atom.name != unique.fluent
            and all(v.name in keys for v in ast.variables(c))]


def _substitute(literal: ast.Literal, mapping: dict[str, ast.Term]) -> ast.Literal:
    """The literal with the variables of ``mapping`` replaced by its terms."""
    def term(t):
        if isinstance(t, ast.Variable):
            return mapping.get(t.name, t)
        if isinstance(t, ast.BinaryOp):
            return ast.BinaryOp(t.span, t.op, term(t.left), term(t.right))
        if isinstance(t, ast.Absolute):
            return ast.Absolute(t.span, term(t.term))
        return t
    atom = literal.atom
    return ast.Literal(literal.span, ast.Atom(atom.span, atom.name, tuple(term(a) for a in atom.args)),
                       literal.negated)


def history_facts(model: Model) -> list[tuple[Checked, str]]:
    """The scenario's records as ASP facts: initial facts are observations at 0."""
    facts = []
    for checked in model.initial:
        literal = checked.node.literal
        value = "false" if literal.negated else "true"
        facts.append((checked, f"obs({term_text(literal.atom)}, {value}, 0)."))
    for checked in model.observations:
        node = checked.node
        value = "true" if node.value else "false"
        facts.append((checked, f"obs({term_text(node.atom)}, {value}, {node.step})."))
    for checked in model.happenings:
        node = checked.node
        facts.append((checked, f"hpd({term_text(node.atom)}, {node.step})."))
    return facts


instance_variables = ast.instance_variables


def literal_text(literal: ast.Literal, binding: dict[str, str] | None = None, flip: bool = False) -> str:
    """A literal as an explanation shows it, its variables replaced by ``binding``'s
    values (those not bound stay as they are); ``flip``: its complement."""
    binding = binding or {}

    def term(t) -> str:
        if isinstance(t, ast.Variable):
            return binding.get(t.name, t.name)
        if isinstance(t, ast.BinaryOp):
            return f"({term(t.left)}{t.op}{term(t.right)})"
        if isinstance(t, ast.Absolute):
            return f"|{term(t.term)}|"
        return term_text(t)
    atom = literal.atom
    text = f"{atom.name}({','.join(term(a) for a in atom.args)})" if atom.args else atom.name
    return ("-" if literal.negated != flip else "") + text


def _objects(document: ast.Document, model: Model) -> list[Block]:
    blocks = []
    for item in document.items:
        if isinstance(item, ast.ObjectDecl):
            names = [i.name for i in item.names if i.name in model.signature.constants]
            if names:
                blocks.append(Block(item.span, quote(document.text, item.span),
                                    (f"{item.sort.name}({';'.join(names)}).",)))
    return blocks


def _statics(model: Model, document: ast.Document, words: Vocabulary) -> list[Block]:
    """Static facts and rules written in this document."""
    blocks = []
    for checked in model.statics:
        node = checked.node
        if node.span.path == document.path:
            rule = _rule(_head_static(node.head), conditions(node.body, None, words), checked.guards)
            blocks.append(_block(checked, document.text, rule))
    return blocks


def _block(checked: Checked, text: str, rule: str) -> Block:
    return Block(checked.node.span, quote(text, checked.node.span), (rule,))


def quote(text: str, span: ast.Span) -> str:
    """The statement's own text on one line, for the comment above its rules:
    its tokens, without the comments in it (whose text would reach the program,
    where a NUL or a newline in it would end the comment early)."""
    chunk = list(ast.source_lines(text)[span.line - 1:span.end_line])
    if not chunk:
        return ""
    if len(chunk) == 1:
        chunk = [chunk[0][span.column - 1:span.end_column - 1]]
    else:
        chunk[0] = chunk[0][span.column - 1:]
        chunk[-1] = chunk[-1][:span.end_column - 1]
    statement = "\n".join(chunk)
    if "%" in statement:
        statement = ast.COMMENT.sub(" ", statement)
    return " ".join(statement.split())


def _rule(head: str, body: list[str], guards: tuple[Guard, ...]) -> str:
    conditions = body + [f"{g.sort}({term_text(g.term)})" for g in guards]
    if not head:
        return _anonymous(f":- {', '.join(conditions)}.")
    return _anonymous(f"{head} :- {', '.join(conditions)}.") if conditions else f"{head}."


_VARIABLE = re.compile(r"(?<![A-Za-z0-9_'])[A-Z][A-Za-z0-9_']*")
_STEP = re.compile(rf"(?<![A-Za-z0-9_']){NOW}(?![A-Za-z0-9_'(])")


def _anonymous(rule: str) -> str:
    """The rule with each variable that it names once, as a whole argument, written
    `_`: gringo then grounds the literal once for its other arguments (projected)
    rather than once for each value of the variable, which nothing else reads. In
    `impossible pickup(R, O) if in_hand(R, O2).` that is the difference between
    objects and objects squared at every step. (A variable named once is in a
    positive literal: anywhere else the rule would be unsafe.) Rules with
    aggregates, conditional literals or strings are left as they are, and so are
    rules without a step, which are ground once (gringo would give their
    projections again at every later ground call)."""
    if any(mark in rule for mark in ('"', "{", ";")) or " : " in rule or not _STEP.search(rule):
        return rule
    names = _VARIABLE.findall(rule)
    once = {name for name in names if names.count(name) == 1}
    if not once:
        return rule

    def replace(match: re.Match) -> str:
        name = match.group(0)
        before, after = rule[:match.start()].rstrip()[-1:], rule[match.end():].lstrip()[:1]
        return "_" if name in once and before in "(," and after in ",)" else name

    return _VARIABLE.sub(replace, rule)


def _schema(predicate: Predicate) -> tuple[str, list[str]]:
    if not predicate.args:
        return predicate.name, []
    variables = [f"X{i}" for i in range(1, len(predicate.args) + 1)]
    guards = [f"{sort}({v})" for sort, v in zip(predicate.args, variables)]
    return f"{predicate.name}({', '.join(variables)})", guards


def _closed_statics(model: Model, path: str) -> set[str]:
    """Statics under the closed world assumption: those whose negation some rule of
    the file ``path`` consults (a negated body literal, an exception, a default's
    complement) and that no rule of any file concludes negatively. A static with a
    negative head, or with a default on it, is open: its negation holds only where
    it is stated."""
    statics = {p.name for p in model.signature.statics()}
    consulted, open_ = set(), set()
    groups = (model.statics, model.constraints, model.causal_laws, model.impossibles,
              model.goals, model.denials, model.cr_rules, model.defaults, model.exceptions)
    for group in groups:
        for checked in group:
            node = checked.node
            here = node.span.path == path
            for condition in getattr(node, "body", ()):
                if here and isinstance(condition, ast.Literal) and condition.negated:
                    consulted.add(condition.atom.name)
            for literal in getattr(node, "unless", ()):
                if here:
                    consulted.add(literal.atom.name)
            head = getattr(node, "head", None)
            if isinstance(node, ast.Default):
                open_.add(head.atom.name)
            elif head is not None and head.negated and not isinstance(node, ast.CausalLaw):
                open_.add(head.atom.name)
    return (consulted - open_) & statics


def instance_term(node) -> str:
    """The term naming one ground instance of a default or CR rule: its name
    over the variables of its head and body, in order of appearance."""
    names = instance_variables(node)
    return f"{node.name.name}({', '.join(names)})" if names else node.name.name


def _guards_over(guards: tuple[Guard, ...], names: set[str], inside: bool = True) -> tuple[Guard, ...]:
    """The guards whose variables all lie in ``names`` (or, with inside=False,
    those with a variable outside them)."""
    def within(guard: Guard) -> bool:
        return {v.name for v in ast.variables(guard.term)} <= names
    return tuple(g for g in guards if within(g) == inside)


def _complement(literal: ast.Literal, step: str | None, words: Vocabulary) -> str:
    flipped = ast.Literal(literal.span, literal.atom, not literal.negated)
    return conditions((flipped,), step, words)[0]


def denies_fluents(checked: Checked, words: Vocabulary) -> bool:
    """Whether a `false if` constraint is on fluents (in step(t)), not on statics only (in base)."""
    return any(isinstance(c, ast.Literal) and c.atom.name in words.fluents for c in checked.node.body)


def denial_block(checked: Checked, text: str, words: Vocabulary, sig) -> Block:
    """A `false if` constraint, on the fluents at step t if it has any. It is
    checked on complete states, where `-f` and "f does not hold" agree in every
    lowering: a negated fluent is `not holds` (in a framed program -holds is only
    a falsity that a law causes)."""
    on_fluents = denies_fluents(checked, words)
    step = NOW if on_fluents else None
    absent = words.fluents if on_fluents else frozenset()
    return _block(checked, text, _rule("", conditions(checked.node.body, step, words, absent),
                                       _safe_guards(checked, checked.node.body, absent, sig)).lstrip())


def _restorable(model: Model, document: ast.Document, out: Lowered, words: Vocabulary) -> None:
    """Defaults, CR rules, preferences and denials written in this document.

    A default `d: h if b unless u.` becomes (textbook, ch. 5, and the paper's Sec. 3)
        alc_body(d(V)) :- b.                      alc_ab(d(V)) :- alc_body(d(V)), not -u.
        h :- alc_body(d(V)), not alc_ab(d(V)), not -h.
    plus the CR rule that may assume its conclusion false: {alc_appl(d(V))} :- alc_body(d(V)).
    and -h :- alc_appl(d(V)); a `plain` default is the textbook's alone, with no CR rule.
    A CR rule `r: h :+ b.` is {alc_appl(r(V))} :- b. h :- alc_appl(r(V)).
    Applications are minimised (cardinality(t)) or kept subset-minimal (subset(t)).
    On the initial state they sit in step(t) under t = 0, with the fluents at t.
    """
    text = document.text
    ours = lambda checked: checked.node.span.path == document.path
    for checked in filter(ours, model.denials):
        target = out.denials if denies_fluents(checked, words) else out.restore_static
        target.append(denial_block(checked, text, words, model.signature))
    for checked in filter(ours, model.defaults + model.cr_rules):
        node = checked.node
        initial = node.initially
        step = NOW if initial else None
        at0 = [f"{NOW} = 0"] if initial else []
        instance = instance_term(node)
        names = {v.name for part in (node.head, *node.body) for v in ast.variables(part)}
        inner = _guards_over(checked.guards, names)
        head = words.holds(node.head, NOW) if initial else conditions((node.head,), None, words)[0]
        complement = _complement(node.head, step, words)
        body = conditions(node.body, step, words)
        rules = []
        if isinstance(node, ast.Default):
            applied = f"alc_body({instance})"
            rules.append(_rule(applied, body + at0, inner))
            for literal in node.unless:
                extra = _guards_over(checked.guards, names, inside=False)
                extra = tuple(g for g in extra if {v.name for v in ast.variables(g.term)}
                              <= names | {v.name for v in ast.variables(literal)})
                rules.append(_rule(f"alc_ab({instance})",
                                   [applied, f"not {_complement(literal, step, words)}"] + at0, extra))
            # On statics a known complement defeats the default for free (the textbook's
            # `not -h`). On the initial state awareness could pick any value that
            # contradicts it, so there the default holds unless its CR rule is
            # applied, at a cost: answer sets that keep the defaults are preferred.
            # A plain default, about statics only (alc.check), has no CR rule.
            defeat = f"not {complement}" if not initial else f"not alc_appl({instance})"
            rules.append(f"{head} :- {applied}, not alc_ab({instance}), {defeat}"
                         + "".join(f", {c}" for c in at0) + ".")
            if initial:
                rules.append(f"alc_defaulted({term_text(node.head.atom)}) :- {applied}, not alc_ab({instance})"
                             + "".join(f", {c}" for c in at0) + ".")
            if not node.plain:
                rules.append(f"{{ alc_appl({instance}) }} :- {applied}, not alc_ab({instance})"
                             + "".join(f", {c}" for c in at0) + ".")
                rules.append(f"{complement} :- alc_appl({instance})" + "".join(f", {c}" for c in at0) + ".")
        else:
            rules.append(_rule(f"{{ alc_appl({instance}) }}", body + at0, inner))
            rules.append(f"{head} :- alc_appl({instance})" + "".join(f", {c}" for c in at0) + ".")
            if initial:
                # Left to awareness the fluent would take either value for free, and
                # the rule would never restore anything: it is unknown unless assumed.
                rules.append(_rule(f"alc_defaulted({term_text(node.head.atom)})", body + at0, inner))
        target = out.restore_initial if initial else out.restore_static
        target.append(Block(node.span, quote(text, node.span), tuple(rules)))
        if getattr(node, "plain", False):
            continue   # nothing applied, nothing to minimise
        domain = [f"{sort}({name})" for name, sorts in checked.sorts
                  if name in names and not ast.is_anonymous(name) for sort in sorts]
        # One ground statement per instance: under t = 0, whether its atoms are in base or step(0).
        condition = ", ".join([f"alc_appl({instance})", f"{NOW} = 0"])
        out.minimize.append(Block(node.span, quote(text, node.span),
                                  (f"#minimize {{ 1@1, {instance} : {condition} }}.",)))
        heuristic_condition = ", ".join(domain + [f"{NOW} = 0"])
        out.heuristics.append(Block(node.span, quote(text, node.span),
                                    (f"#heuristic alc_appl({instance})"
                                     + (f" : {heuristic_condition}" if heuristic_condition else "")
                                     + ". [1, false]",)))
    defaults = {c.node.name.name: c.node for c in model.defaults}
    for checked in filter(ours, model.exceptions):
        # The textbook's `ab(d(t..)) :- body.`, beside the default's own alc_ab rules.
        node = checked.node
        initial = defaults[node.instance.name].initially
        body = conditions(node.body, NOW if initial else None, words) + ([f"{NOW} = 0"] if initial else [])
        rule = _rule(f"alc_ab({term_text(node.instance)})", body, checked.guards)
        target = out.restore_initial if initial else out.restore_static
        target.append(Block(node.span, quote(text, node.span), (rule,)))
    for checked in filter(ours, model.preferences):
        node = checked.node
        better, worse = defaults[node.preferred.name], defaults[node.over.name]
        target = out.restore_initial if better.initially or worse.initially else out.restore_static
        target.append(Block(node.span, quote(text, node.span), (_preference_rule(better, worse, words),)))
    for chain in implied_preferences(model, document):
        better, worse = defaults[chain[0].preferred.name], defaults[chain[-1].over.name]
        target = out.restore_initial if better.initially or worse.initially else out.restore_static
        last = next(node for node in reversed(chain) if node.span.path == document.path)
        texts = {d.path: d.text for d in model.documents}
        source = " ".join(quote(texts[node.span.path], node.span) for node in chain)
        target.append(Block(last.span, source, (_preference_rule(better, worse, words),),
                            tuple(node.span for node in chain if node is not last)))


def _preference_rule(better: ast.Default, worse: ast.Default, words: Vocabulary) -> str:
    """`prefer better over worse`: ``worse`` is blocked wherever ``better`` applies
    and is in force (its head not known false; for an `initially` default, its CR
    rule not applied). The instances are related through variables of one name."""
    in_force = (f"not alc_appl({instance_term(better)})" if better.initially
                else f"not {_complement(better.head, None, words)}")
    body = [f"alc_body({instance_term(worse)})", f"alc_body({instance_term(better)})",
            f"not alc_ab({instance_term(better)})", in_force]
    if better.initially or worse.initially:
        body.append(f"{NOW} = 0")
    return f"alc_ab({instance_term(worse)}) :- {', '.join(body)}."


def implied_preferences(model: Model, document: ast.Document) -> list[tuple[ast.Preference, ...]]:
    """The preferences that transitivity adds (`prefer a over b` and `prefer b over
    c`: a over c) and that this document's completes: each as its shortest chain of
    written preferences, in order of the defaults' names. A pair written, or
    implied by the documents before this one, is left out."""
    index = [d.path for d in model.documents].index(document.path)
    earlier = {d.path for d in model.documents[:index]}
    now = earlier | {document.path}
    before = _preference_chains([c.node for c in model.preferences if c.node.span.path in earlier])
    after = _preference_chains([c.node for c in model.preferences if c.node.span.path in now])
    return [chain for pair, chain in sorted(after.items()) if len(chain) > 1 and pair not in before]


def _preference_chains(preferences: list[ast.Preference]) -> dict[tuple[str, str], tuple[ast.Preference, ...]]:
    """Every (a, c) such that a chain of ``preferences`` leads from a down to c,
    with a shortest such chain (the check refuses cycles)."""
    below: dict[str, list[ast.Preference]] = {}
    for node in preferences:
        below.setdefault(node.preferred.name, []).append(node)
    chains = {}
    for start in sorted(below):
        queue = [(start, ())]
        seen = {start}
        for name, chain in queue:
            for node in below.get(name, ()):
                if node.over.name not in seen:
                    seen.add(node.over.name)
                    found = chain + (node,)
                    chains[(start, node.over.name)] = found
                    queue.append((node.over.name, found))
    return chains


def conditions(body, step: str | None, words: Vocabulary, absent: frozenset[str] = frozenset()) -> list[str]:
    """A fluent literal becomes holds/-holds at the step (in ``words``); statics and
    sorts stay atoms; comparisons stay as they are. A negated fluent of ``absent``
    becomes `not holds(...)`: a defined fluent's closed world, and in a framed
    program every state's completeness, make the two the same (see ``framing``;
    ``_safe_guards`` gives the variables the sorts the literal no longer binds)."""
    out = []
    for condition in body:
        if isinstance(condition, ast.Comparison):
            out.append(f"{term_text(condition.left)} {condition.op} {term_text(condition.right)}")
        elif isinstance(condition, ast.Naf):   # on a static or a sort: the checks rewrote a fluent's
            out.append("not " + conditions((condition.literal,), step, words)[0])
        elif step is not None and condition.negated and condition.atom.name in absent:
            out.append(f"not {words.holds(ast.Literal(condition.span, condition.atom, False), step)}")
        elif step is not None and condition.atom.name in words.fluents:
            out.append(words.holds(condition, step))
        else:
            out.append(("-" if condition.negated else "") + term_text(condition.atom))
    # A literal written twice is one condition; gringo's work grew with the cube
    # of the repetitions (15.5 s to ground `f(X)` 400 times in one body).
    return list(dict.fromkeys(out)) if len(out) > 1 else out


def _safe_guards(checked: Checked, body, absent: frozenset[str], sig, actions=()) -> tuple[Guard, ...]:
    """The checker's guards, and the sort guards that a negated fluent of
    ``absent`` no longer gives: `conditions` writes that literal as
    `not holds(...)`, which binds nothing and narrows nothing, where the checker
    counted it as binding its variables to its argument sorts (D is a door in
    `has_location(R, D), -is_open(D)` only because of is_open)."""
    bound: dict[str, list[str]] = {}

    def bind(atom) -> None:
        predicate = sig.predicates.get(atom.name)
        sorts = predicate.args if predicate else (atom.name,) * len(atom.args)
        for sort, arg in zip(sorts, atom.args):
            if isinstance(arg, ast.Variable):
                bound.setdefault(arg.name, []).append(sort)

    for action in actions:
        bind(action)
    loose: list[str] = []
    for condition in body:
        if not isinstance(condition, ast.Literal):
            continue
        if condition.negated and condition.atom.name in absent:
            loose.extend(v.name for v in ast.variables(condition))
        else:
            bind(condition.atom)
    guarded = {(g.sort, g.term.name) for g in checked.guards if isinstance(g.term, ast.Variable)}
    sorts = dict(checked.sorts)
    extra = []
    for name in dict.fromkeys(loose):
        for sort in sorts.get(name, ()):
            if (sort, name) in guarded or any(sig.is_subsort(b, sort) for b in bound.get(name, ())):
                continue
            extra.append(Guard(sort, ast.Variable(checked.node.span, name)))
    return checked.guards + tuple(extra)


def _head_static(literal: ast.Literal) -> str:
    return ("-" if literal.negated else "") + term_text(literal.atom)


def term_text(term) -> str:
    """A term, atom or arithmetic expression in ASP syntax."""
    if isinstance(term, ast.Atom):
        if not term.args:
            return term.name
        return f"{term.name}({', '.join(term_text(a) for a in term.args)})"
    if isinstance(term, (ast.Variable, ast.Constant)):
        return term.name
    if isinstance(term, ast.Integer):
        return str(term.value)
    if isinstance(term, ast.BinaryOp):
        return f"({term_text(term.left)}{term.op}{term_text(term.right)})"
    if isinstance(term, ast.Absolute):
        return f"|{term_text(term.term)}|"
    raise TypeError(f"not a term: {term!r}")
