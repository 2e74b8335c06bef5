"""Relevance: which part of the domain each action needs a belief over.

Lifted, at compile time (``lifted_relevance``): for every action, the fluents its
causal laws change, the fluents in the bodies of its causal laws and executability
conditions, closed under the state constraints that connect them, and the sorts of
their arguments.

Ground, for one transition <s1, a, s2> (``lower_relevance`` writes the ASP rules
of the program part ``relevance(t)``, ``ground_relevance`` reads them off a plan):
the relevant object constants of REBA (Sridharan et al., JAIR 2019):

1. the constants of the actions that occur;
2. the arguments of every fluent whose value differs between s1 and s2
   (``alc_changed``), defined fluents included;
3. the arguments of the fluent literals of the action's executability conditions
   that hold in s1 (``alc_condition``), instantiated with the action's arguments.
   A literal that has variables beyond the action's counts only when a positive
   fluent literal of the same condition that holds in s1 binds them: a negative
   literal such as ``-is_open(D)`` holds for every closed door, and REBA's text
   read literally would make every closed door relevant to every move.

A ground fluent is relevant when all its arguments are (``alc_relevant_fluent``).
The part is never grounded by the planner; the step of a transition is the step
of its first state, so the part grounded for ``t`` describes steps t-1 -> t.
"""

from __future__ import annotations

from dataclasses import dataclass

import clingo

from alc import ast
from alc.check import Checked, Model
from alc.errors import NoAnswerSet
from alc.lower import Block, constraint_block, denial_block, denies_fluents, quote, term_text as _term, vocabulary
from alc.names import STEP
from alc.partition import Partition
from alc.signature import Predicate

BEFORE = f"{STEP}-1"
CHANGED, CONDITION, MENTIONED = "alc_changed", "alc_condition", "alc_mentioned"
TRANSITION = "alc_transition"   # alc_transition(I): the template's, for every transition
RELEVANT_OBJECT, RELEVANT_FLUENT = "alc_relevant_object", "alc_relevant_fluent"
PART = "relevance"


@dataclass(frozen=True, slots=True)
class ActionRelevance:
    """The lifted relevant part of the domain for one action (names sorted)."""

    action: str
    changed: tuple[str, ...]
    conditions: tuple[str, ...]
    fluents: tuple[str, ...]
    sorts: tuple[str, ...]


def lifted_relevance(model: Model) -> dict[str, ActionRelevance]:
    """For every action (by name), its relevant fluents and their argument sorts."""
    sig = model.signature
    fluents = {p.name for p in sig.fluents()}
    changed: dict[str, set[str]] = {}
    conditions: dict[str, set[str]] = {}
    for checked in model.causal_laws:
        name = checked.node.action.name
        changed.setdefault(name, set()).add(checked.node.head.atom.name)
        conditions.setdefault(name, set()).update(_body_fluents(checked.node.body, fluents))
    for checked in model.impossibles:
        for atom in checked.node.actions:
            conditions.setdefault(atom.name, set()).update(_body_fluents(checked.node.body, fluents))
    linked = _linked(model.constraints, fluents)
    result = {}
    for action in sorted(sig.actions(), key=lambda p: p.name):
        mine, needed = changed.get(action.name, set()), conditions.get(action.name, set())
        relevant = set().union(*(linked.get(name, {name}) for name in mine | needed))
        sorts = set(action.args)
        for name in relevant:
            sorts |= set(sig.predicates[name].args)
        result[action.name] = ActionRelevance(action.name, tuple(sorted(mine)),
                                              tuple(sorted(needed)), tuple(sorted(relevant)),
                                              tuple(sorted(sorts)))
    return result


def _body_fluents(body, fluents: set[str]) -> set[str]:
    return {c.atom.name for c in body if isinstance(c, ast.Literal) and c.atom.name in fluents}


def _linked(constraints: list[Checked], fluents: set[str]) -> dict[str, set[str]]:
    """For each fluent in a state constraint, every fluent joined to it through
    state constraints (a constraint joins its head and its body's fluents): the
    closure of a set of relevant fluents under "a constraint whose head or body
    has a relevant fluent makes all of its fluents relevant" is the union of the
    sets of its members. Computed once for all actions: one scan of the
    constraints per action and round made the manifest of 10,000 laws take
    seconds."""
    joined = Partition()
    for checked in constraints:
        joined.join([checked.node.head.atom.name, *_body_fluents(checked.node.body, fluents)])
    members = joined.classes()
    return {name: members[joined.root(name)] for name in joined}


# --- the ASP rules of ground relevance ---------------------------------------------

@dataclass(frozen=True, slots=True)
class RelevanceRules:
    """The blocks of the ``relevance(t)`` part, by the REBA rule they implement,
    and of the ``state(t)`` part: the state constraints that derive what holds,
    and the closed world for the negative literals their bodies use."""

    actions: tuple[Block, ...]
    conditions: tuple[Block, ...]
    arguments: tuple[Block, ...]
    state: tuple[Block, ...]
    closure: tuple[Block, ...]


def lower_relevance(model: Model) -> RelevanceRules:
    """The rules that derive, for the transition from t-1 to t, the relevant
    objects and fluents from the actions that occur and the two states; and those
    that complete a state given as its true basic fluents (the domain's own
    constraints)."""
    sig = model.signature
    fluents = frozenset(p.name for p in sig.fluents())
    actions = []
    for predicate in sorted(sig.actions(), key=lambda p: p.name):
        term, variables = _pattern(predicate)
        rules = tuple(f"{RELEVANT_OBJECT}({v}, {BEFORE}) :- occurs({term}, {BEFORE}), {STEP} > 0."
                      for v in variables)
        if rules:
            actions.append(Block(None, f"the constants of {predicate.name}", rules))
    conditions = [block for checked in model.impossibles
                  if (block := _condition_block(checked, model, fluents)) is not None]
    arguments = []
    for predicate in sorted(sig.fluents(), key=lambda p: p.name):
        term, variables = _pattern(predicate)
        rules = [f"{RELEVANT_OBJECT}({v}, {BEFORE}) :- {MENTIONED}({term}, {BEFORE})."
                 for v in variables]
        body = [f"{RELEVANT_OBJECT}({v}, {BEFORE})" for v in variables] or [f"{TRANSITION}({BEFORE})"]
        # The declaration's sorts, not fluent/2: the declarations are in their own
        # part (signature), which a reader of the relevant part need not ground.
        body += [f"{sort}({v})" for sort, v in zip(predicate.args, variables)]
        rules.append(f"{RELEVANT_FLUENT}({term}, {BEFORE}) :- {', '.join(body)}.")
        arguments.append(Block(None, f"the arguments of {predicate.name}", tuple(rules)))
    state, closure = _state(model, fluents)
    return RelevanceRules(tuple(actions), tuple(conditions), tuple(arguments), state, closure)


def _state(model: Model, fluents: frozenset[str]) -> tuple[tuple[Block, ...], tuple[Block, ...]]:
    """The blocks of the domain's constraints with a positive head, and of its
    denials on fluents, lowered over holds/2 (the given state is a set of holds
    facts; see ``alc.lower.Vocabulary``); and a closed world for each negative
    fluent literal of their bodies. Everything else that is not derived true is
    false (``not holds``): the given state is taken as consistent, so the negative
    heads (uniqueness), which only check it, and a closed world over every fluent
    of the domain, which costs millions of atoms at scale, are left out."""
    text = model.domain.text
    words = vocabulary(model, indexed=False)
    positive = [c for c in model.constraints if not c.node.head.negated]
    denials = [c for c in model.denials
               if c.node.span.path == model.domain.path and denies_fluents(c, words)]
    state = tuple([constraint_block(c, text, words, model.signature) for c in positive]
                  + [denial_block(c, text, words, model.signature) for c in denials])
    closure, seen = [], set()
    for checked in [*positive, *model.denials]:
        sorts = dict(checked.sorts)
        for literal in checked.node.body:
            if not (isinstance(literal, ast.Literal) and literal.negated and literal.atom.name in fluents):
                continue
            atom = _term(literal.atom)
            guards = [f"{sort}({v})" for v in sorted({v.name for v in ast.variables(literal)})
                      for sort in sorts.get(v, ())]
            rule = f"-holds({atom}, {STEP}) :- {', '.join(guards + [f'not holds({atom}, {STEP})'])}."
            if rule not in seen:
                seen.add(rule)
                closure.append(Block(checked.node.span, quote(model.domain.text, checked.node.span), (rule,)))
    return state, tuple(closure)


def _pattern(predicate: Predicate) -> tuple[str, list[str]]:
    variables = [f"X{i}" for i in range(1, len(predicate.args) + 1)]
    term = f"{predicate.name}({', '.join(variables)})" if variables else predicate.name
    return term, variables


def _condition_block(checked: Checked, model: Model, fluents: frozenset[str]) -> Block | None:
    """REBA's rule 3 for one executability condition: one rule per fluent literal."""
    node = checked.node
    action_vars = {v.name for atom in node.actions for v in ast.variables(atom)}
    literals = [c for c in node.body if isinstance(c, ast.Literal) and c.atom.name in fluents]
    filters = [c for c in node.body if c not in literals]
    occurs = [f"occurs({_term(atom)}, {BEFORE})" for atom in node.actions]
    sorts = dict(checked.sorts)
    rules = []
    for literal in literals:
        free = {v.name for v in ast.variables(literal)} - action_vars
        anchors = []
        if literal.negated and free:
            anchors = [other for other in literals if other is not literal and not other.negated
                       and free & {v.name for v in ast.variables(other)}]
            anchored = {v.name for other in anchors for v in ast.variables(other)}
            if not free <= anchored:
                continue
        body = occurs + [_holds(literal)] + [_holds(a) for a in anchors]
        body += [_condition(c) for c in filters]
        # Every variable keeps the sort inferred for the whole condition: a dropped
        # literal may be what narrowed it (D in `has_location(R, D), -is_open(D)`).
        mentioned = {v.name for c in [*node.actions, literal, *anchors, *filters] for v in ast.variables(c)}
        guards = [f"{sort}({name})" for name in sorted(mentioned) for sort in sorts.get(name, ())]
        rules.append(f"{CONDITION}({_term(literal.atom)}, {BEFORE}) :- "
                     f"{', '.join(body + guards + [f'{STEP} > 0'])}.")
    if not rules:
        return None
    return Block(node.span, quote(model.domain.text, node.span), tuple(rules))


def _holds(literal: ast.Literal) -> str:
    # `not holds` for a negative literal: see the template (the variables are bound
    # by the action, the anchors and the sort guards, so the instance is a fluent).
    return f"{'not ' if literal.negated else ''}holds({_term(literal.atom)}, {BEFORE})"


def _condition(condition) -> str:
    if isinstance(condition, ast.Comparison):
        return f"{_term(condition.left)} {condition.op} {_term(condition.right)}"
    if isinstance(condition, ast.Naf):
        return "not " + _condition(condition.literal)
    return ("-" if condition.negated else "") + _term(condition.atom)


# --- reading ground relevance off a plan -------------------------------------------

@dataclass(frozen=True, slots=True)
class TransitionRelevance:
    """The relevant part of the transition from ``step`` to ``step + 1``."""

    step: int
    actions: tuple[str, ...]
    objects: tuple[str, ...]
    fluents: tuple[str, ...]
    changed: tuple[str, ...]


def ground_relevance(compiled, plan=None) -> list[TransitionRelevance]:
    """The relevant constants and fluents of every transition of the history and
    of ``plan`` (a ``PlanResult`` or a sequence of ``Step``): what is relevant in
    some preferred answer set in which the plan's actions, and no other agent
    actions, occur (clingo's brave consequences)."""
    from alc.solve import Mode, Session, only_these_actions

    steps = list(plan.plans[0]) if hasattr(plan, "plans") and plan.plans else list(plan or [])
    start = compiled.lowered_scenario.current_step if compiled.lowered_scenario else 0
    horizon = max([start] + [s.step + 1 for s in steps])
    model = compiled.model
    session = Session(compiled.programs(), Mode(restoring=model.restoring), every_model=True,
                      extra=only_these_actions([(a, s.step) for s in steps for a in s.actions]))
    # Brave consequences, not every answer set: unknown initial fluents multiply those.
    session.control.configuration.solve.enum_mode = "brave"
    session.grow(horizon, also=[(PART, [clingo.Number(t)]) for t in range(1, horizon + 1)])
    models = session.models()
    if not models:
        raise NoAnswerSet("no answer set executes the plan from the history")
    return _transitions([symbol for atoms in models for symbol in atoms], horizon)


def _transitions(symbols, horizon: int) -> list[TransitionRelevance]:
    found = {step: {"actions": set(), "objects": set(), "fluents": set(), "changed": set()}
             for step in range(horizon)}
    names = {"occurs": "actions", RELEVANT_OBJECT: "objects", RELEVANT_FLUENT: "fluents",
             CHANGED: "changed"}
    for symbol in symbols:
        key = names.get(symbol.name)
        if key is None or not symbol.positive or len(symbol.arguments) != 2:
            continue
        value, step = symbol.arguments
        if step.type == clingo.SymbolType.Number and step.number in found:
            found[step.number][key].add(str(value))
    return [TransitionRelevance(step, *(tuple(sorted(found[step][k])) for k in
                                        ("actions", "objects", "fluents", "changed")))
            for step in range(horizon)]
