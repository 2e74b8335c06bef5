"""W1xx: declarations and their use (and W403 for an exogenous action with no
effect at all, which needs no solver).

What counts as a use is gathered from the domain's laws and from every scenario
linted with it (see alc/lint/project.py): a sort is used when a static, fluent or
action takes it, a body tests it (`place(L)`), an object belongs to it, or a sort
below it is used; a static is used when a body, exception or goal consults it; a
fluent or action when anything mentions it. (A static that laws only conclude
is used: a domain may exist to answer `alc query` about it.)
"""

from __future__ import annotations

from dataclasses import dataclass, field

from alc import ast
from alc.check import Model
from alc.diagnostics import Diagnostics
from alc.signature import AGENT, BASIC, DEFINED, EXOGENOUS, STATIC, Signature

HEAD, BODY, ACTION, RECORD = "head", "body", "action", "record"


def mentions(item):
    """(place, atom) for every atom of a statement, in order. Body conditions,
    exceptions and goals are BODY; the actions of causal laws, executability
    conditions and happenings are ACTION; initial facts and observations RECORD."""
    if isinstance(item, ast.CausalLaw):
        yield ACTION, item.action
        yield HEAD, item.head.atom
    elif isinstance(item, ast.Impossible):
        for atom in item.actions:
            yield ACTION, atom
    elif isinstance(item, (ast.StateConstraint, ast.CrRule, ast.Default)):
        yield HEAD, item.head.atom
    elif isinstance(item, ast.InitialFact):
        yield RECORD, item.literal.atom
    elif isinstance(item, ast.Observation):
        yield RECORD, item.atom
    elif isinstance(item, ast.Happening):
        yield ACTION, item.atom
    for condition in getattr(item, "body", ()):
        if isinstance(condition, ast.Literal):
            yield BODY, condition.atom
        elif isinstance(condition, ast.Naf):
            yield BODY, condition.literal.atom
    for literal in getattr(item, "unless", ()):
        yield BODY, literal.atom


def constants(item) -> set[str]:
    """The object constants a statement names."""
    return {node.name for node in ast.walk(item) if type(node) is ast.Constant}


@dataclass
class Uses:
    """What the documents mention: predicates by place, sorts tested in bodies,
    the sorts objects are declared of, and the constants named."""

    places: dict[str, set[str]] = field(default_factory=dict)
    tested_sorts: set[str] = field(default_factory=set)
    object_sorts: set[str] = field(default_factory=set)
    named: set[str] = field(default_factory=set)


def gather(signature: Signature, documents) -> Uses:
    uses = Uses()
    for document in documents:
        for item in document.items:
            if isinstance(item, ast.ObjectDecl):
                uses.object_sorts.add(item.sort.name)
                continue
            for place, atom in mentions(item):
                if place == BODY and atom.name in signature.sorts:
                    uses.tested_sorts.add(atom.name)
                else:
                    uses.places.setdefault(atom.name, set()).add(place)
            uses.named |= constants(item)
    return uses


def changeable(model: Model) -> set[str]:
    """The fluents some action can change: heads of causal laws, then, to a
    fixpoint, heads of state constraints whose body has a changeable fluent."""
    found = {c.node.head.atom.name for c in model.causal_laws}
    while True:
        grown = set(found)
        for checked in model.constraints:
            node = checked.node
            if any(isinstance(c, ast.Literal) and c.atom.name in found for c in node.body):
                grown.add(node.head.atom.name)
        if grown == found:
            return found
        found = grown


def argument_sorts(signature: Signature) -> set[str]:
    return {sort for p in signature.predicates.values() for sort in p.args}


def inhabited(signature: Signature, sort: str, object_sorts: set[str]) -> bool:
    """Whether the sort has a value in the signature, or a scenario declares an
    object of it or of a sort below it."""
    return bool(signature.members(sort)) or bool(signature.descendants(sort) & object_sorts)


def check_declarations(model: Model, scenarios, diagnostics: Diagnostics) -> None:
    """W101-W109 and the syntactic half of W403 on a domain, with the scenarios
    (parsed documents) linted together with it."""
    sig = model.signature
    domain = model.domain
    uses = gather(sig, [domain, *scenarios])
    taken = argument_sorts(sig)
    referenced = taken | uses.tested_sorts | uses.object_sorts
    for name, sort in sig.sorts.items():
        if sort.span.path != domain.path:
            continue
        if not (sig.descendants(name) & referenced):
            diagnostics.report("unused-sort", sort.span,
                               f"the sort `{name}` is never used: no static, fluent or action takes it, "
                               "no law tests it, and no object belongs to it",
                               help="remove it, or use it in a declaration")
        elif (name in taken or name in uses.tested_sorts) and not inhabited(sig, name, uses.object_sorts):
            diagnostics.report("empty-sort", sort.span,
                               f"the sort `{name}` has no objects, here or in any scenario beside this domain: "
                               "nothing that takes it has an instance",
                               help=f"declare its objects: `objects x : {name}.`, in the domain or in a scenario")
    reachable = taken | uses.tested_sorts
    for name, constant in sig.constants.items():
        if constant.span.path == domain.path:
            unused_object(sig, constant, reachable, uses.named, diagnostics)
    moving = changeable(model)
    effects = {c.node.action.name for c in model.causal_laws}
    defined_by = {c.node.head.atom.name for c in model.constraints}
    for predicate in sig.predicates.values():
        name, places = predicate.name, uses.places.get(predicate.name, set())
        if predicate.kind == STATIC:
            if not places:
                diagnostics.report("unused-static", predicate.span,
                                   f"the static `{name}` is never used: no law, default or goal mentions it",
                                   help="remove it")
        elif predicate.is_fluent and not places:
            diagnostics.report("unused-fluent", predicate.span,
                               f"the fluent `{name}` is never used: no law, default, goal or record mentions it",
                               help="remove it")
        elif predicate.kind == BASIC and name not in moving:
            diagnostics.report("unchanging-basic-fluent", predicate.span,
                               f"no action changes `{name}`: no causal law has it as head, "
                               "nor a state constraint whose body a causal law changes; "
                               "it keeps its initial value in every history",
                               help="declare it a static if it never changes, or add the causal law that changes it")
        elif predicate.kind == DEFINED and name not in defined_by:
            diagnostics.report("defined-fluent-without-rule", predicate.span,
                               f"the defined fluent `{name}` is the head of no state constraint: "
                               "it is false in every state",
                               help=f"add the state constraint that defines it: `{name}(...) if ...`")
        elif predicate.is_action and not places:
            diagnostics.report("unused-action", predicate.span,
                               f"the action `{name}` is never used: no law or happening mentions it",
                               help="remove it, or add its causal laws")
        elif predicate.kind == AGENT and name not in effects:
            diagnostics.report("action-without-effects", predicate.span,
                               f"the action `{name}` has no effects: no causal law names it",
                               help=f"add a causal law: `{name}(...) causes ...`")
        elif predicate.kind == EXOGENOUS and name not in effects:
            diagnostics.report("unobservable-exogenous-action", predicate.span,
                               f"the exogenous action `{name}` has no effects, so no observation "
                               "could ever reveal that it happened",
                               help=f"add the causal laws that say what `{name}` changes")


def unused_object(sig: Signature, constant, reachable: set[str], named: set[str],
                  diagnostics: Diagnostics) -> None:
    """W105 for one object: no static, fluent or action takes a sort it belongs to,
    no body tests such a sort, and no statement names it."""
    if constant.name in named:
        return
    if any(sig.is_subsort(constant.sort, sort) for sort in reachable):
        return
    diagnostics.report("unused-object", constant.span,
                       f"the object `{constant.name}` is never used: it is a `{constant.sort}`, "
                       "and no static, fluent or action takes that sort or a sort above it",
                       help="remove it, or declare it of the sort it is meant for")
