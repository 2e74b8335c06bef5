"""Checked model to ASP rules: the Gelfond-Kahl translation of AL.

Lowering builds ``Block``s: the rules one AL statement becomes, with the statement's
span, grouped by program part. Templates only lay them out. The step is written
``t`` inside ``#program step(t).``; the part is grounded for t = 0, 1, 2, ...,
and every rule of a transition carries ``t > 0`` so that step(0) holds only the
initial state.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from alc import ast
from alc.check import Checked, Guard, Model
from alc.signature import STATIC, Predicate

NOW = "t"
BEFORE = "t-1"


@dataclass(frozen=True, slots=True)
class Block:
    """The rules lowered from one AL statement (``span`` is None for generated ones)."""

    span: ast.Span | None
    source: str
    rules: tuple[str, ...]


@dataclass
class Lowered:
    """The domain-specific rules, by program part; the standard axioms live in the template."""

    sorts: list[Block] = field(default_factory=list)
    declarations: list[Block] = field(default_factory=list)
    statics: list[Block] = field(default_factory=list)
    static_closure: list[Block] = field(default_factory=list)
    constraints: list[Block] = field(default_factory=list)
    causal_laws: list[Block] = field(default_factory=list)
    impossibles: list[Block] = field(default_factory=list)
    # scenario
    history: list[Block] = field(default_factory=list)
    goals: list[Block] = field(default_factory=list)
    current_step: int = 0


def lower_domain(model: Model) -> Lowered:
    """The rules of the system description: signature, statics and laws."""
    out = Lowered()
    sig = model.signature
    text = model.domain.text
    fluents = frozenset(p.name for p in sig.fluents())
    for name in sorted(sig.sorts):
        sort = sig.sorts[name]
        rules = []
        if sort.range is not None:
            rules.append(f"{name}({sort.range[0]}..{sort.range[1]}).")
        for parent in sort.parents:
            rules.append(f"{parent}(X) :- {name}(X).")
        if rules:
            out.sorts.append(Block(sort.span, _quote(text, sort.span), tuple(rules)))
    out.sorts.extend(_objects(model.domain, model))
    for predicate in sig.predicates.values():
        if predicate.kind == STATIC:
            continue
        family = "fluent" if predicate.is_fluent else "action"
        term, guards = _schema(predicate)
        rule = f"{family}({predicate.kind}, {term})" + (f" :- {', '.join(guards)}." if guards else ".")
        out.declarations.append(Block(predicate.span, _quote(text, predicate.span), (rule,)))
    out.statics.extend(_statics(model, model.domain, fluents))
    for name in sorted(_negated_statics(model)):
        predicate = sig.predicates[name]
        term, guards = _schema(predicate)
        body = ", ".join(guards + [f"not {term}"])
        out.static_closure.append(Block(None, f"closed world for the static {name}",
                                        (f"-{term} :- {body}.",)))
    for checked in model.constraints:
        node = checked.node
        out.constraints.append(_block(checked, text, _rule(
            _holds(node.head, NOW), _conditions(node.body, NOW, fluents), checked.guards)))
    for checked in model.causal_laws:
        node = checked.node
        body = [f"occurs({_term(node.action)}, {BEFORE})"] + _conditions(node.body, BEFORE, fluents)
        out.causal_laws.append(_block(checked, text, _rule(
            _holds(node.head, NOW), body + [f"{NOW} > 0"], checked.guards)))
    for checked in model.impossibles:
        node = checked.node
        first, *rest = node.actions
        body = [f"occurs({_term(a)}, {BEFORE})" for a in rest] + _conditions(node.body, BEFORE, fluents)
        out.impossibles.append(_block(checked, text, _rule(
            f"-occurs({_term(first)}, {BEFORE})", body + [f"{NOW} > 0"], checked.guards)))
    return out


def lower_scenario(model: Model) -> Lowered:
    """The facts of the history and the goal of a scenario."""
    out = Lowered(current_step=model.current_step())
    fluents = frozenset(p.name for p in model.signature.fluents())
    document = model.documents[-1]
    text = document.text
    out.sorts.extend(_objects(document, model))
    out.statics.extend(_statics(model, document, fluents))
    for checked in model.initial:
        literal = checked.node.literal
        value = "false" if literal.negated else "true"
        out.history.append(_block(checked, text, f"obs({_term(literal.atom)}, {value}, 0)."))
    for checked in model.observations:
        node = checked.node
        value = "true" if node.value else "false"
        out.history.append(_block(checked, text, f"obs({_term(node.atom)}, {value}, {node.step})."))
    for checked in model.happenings:
        node = checked.node
        out.history.append(_block(checked, text, f"hpd({_term(node.atom)}, {node.step})."))
    parts = []
    for index, checked in enumerate(model.goals, start=1):
        head = f"alc_goal({index}, {NOW})"
        parts.append(head)
        out.goals.append(_block(checked, text, _rule(head, _conditions(checked.node.body, NOW, fluents), checked.guards)))
    if parts:
        out.goals.append(Block(None, "the goal: every goal statement holds",
                               (f"goal({NOW}) :- {', '.join(parts)}.",)))
    return out


def _objects(document: ast.Document, model: Model) -> list[Block]:
    blocks = []
    for item in document.items:
        if isinstance(item, ast.ObjectDecl):
            names = [i.name for i in item.names if i.name in model.signature.constants]
            if names:
                blocks.append(Block(item.span, _quote(document.text, item.span),
                                    (f"{item.sort.name}({';'.join(names)}).",)))
    return blocks


def _statics(model: Model, document: ast.Document, fluents: frozenset[str]) -> list[Block]:
    """Static facts and rules written in this document."""
    blocks = []
    for checked in model.statics:
        node = checked.node
        if node.span.path == document.path:
            rule = _rule(_head_static(node.head), _conditions(node.body, None, fluents), checked.guards)
            blocks.append(_block(checked, document.text, rule))
    return blocks


def _block(checked: Checked, text: str, rule: str) -> Block:
    return Block(checked.node.span, _quote(text, checked.node.span), (rule,))


def _quote(text: str, span: ast.Span) -> str:
    """The statement's own text on one line, for the comment above its rules."""
    lines = text.splitlines()
    chunk = lines[span.line - 1:span.end_line]
    if not chunk:
        return ""
    if len(chunk) == 1:
        chunk = [chunk[0][span.column - 1:span.end_column - 1]]
    else:
        chunk[0] = chunk[0][span.column - 1:]
        chunk[-1] = chunk[-1][:span.end_column - 1]
    return " ".join(" ".join(chunk).split())


def _rule(head: str, body: list[str], guards: tuple[Guard, ...]) -> str:
    conditions = body + [f"{g.sort}({_term(g.term)})" for g in guards]
    return f"{head} :- {', '.join(conditions)}." if conditions else f"{head}."


def _schema(predicate: Predicate) -> tuple[str, list[str]]:
    if not predicate.args:
        return predicate.name, []
    variables = [f"X{i}" for i in range(1, len(predicate.args) + 1)]
    guards = [f"{sort}({v})" for sort, v in zip(predicate.args, variables)]
    return f"{predicate.name}({', '.join(variables)})", guards


def _negated_statics(model: Model) -> set[str]:
    """Statics that some body uses negated: they get a closed-world rule."""
    statics = {p.name for p in model.signature.statics()}
    found = set()
    groups = (model.statics, model.constraints, model.causal_laws, model.impossibles, model.goals)
    for group in groups:
        for checked in group:
            for condition in getattr(checked.node, "body", ()):
                if isinstance(condition, ast.Literal) and condition.negated and condition.atom.name in statics:
                    found.add(condition.atom.name)
    return found


def _conditions(body, step: str | None, fluents: frozenset[str]) -> list[str]:
    """A fluent literal becomes holds/-holds at the step; statics and sorts stay
    atoms; comparisons stay as they are."""
    out = []
    for condition in body:
        if isinstance(condition, ast.Comparison):
            out.append(f"{_term(condition.left)} {condition.op} {_term(condition.right)}")
        elif step is not None and condition.atom.name in fluents:
            out.append(_holds(condition, step))
        else:
            out.append(("-" if condition.negated else "") + _term(condition.atom))
    return out


def _holds(literal: ast.Literal, step: str) -> str:
    return f"{'-' if literal.negated else ''}holds({_term(literal.atom)}, {step})"


def _head_static(literal: ast.Literal) -> str:
    return ("-" if literal.negated else "") + _term(literal.atom)


def _term(term) -> str:
    if isinstance(term, ast.Atom):
        if not term.args:
            return term.name
        return f"{term.name}({', '.join(_term(a) for a in term.args)})"
    if isinstance(term, (ast.Variable, ast.Constant)):
        return term.name
    if isinstance(term, ast.Integer):
        return str(term.value)
    if isinstance(term, ast.BinaryOp):
        return f"({_term(term.left)}{term.op}{_term(term.right)})"
    raise TypeError(f"not a term: {term!r}")
