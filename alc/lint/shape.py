"""W2xx: the shape of laws.

W201 pairs the causal laws of one action whose heads are a literal and its
complement, unifies the two laws (renamed apart), and keeps the pairs whose
unified bodies are not contradictory on their face and whose variables' sorts
can meet; alc/lint/states.py then asks clingo whether some state of the domain's
objects lets both laws fire while the action is executable. W202 counts the
occurrences of each variable in a law.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from alc import ast
from alc.check import Checked, Model
from alc.diagnostics import Diagnostics, suggest
from alc.lower import term_text
from alc.signature import Signature

RENAMED = "__2"


@dataclass(frozen=True)
class Conflict:
    """Two causal laws of one action, unified: the action, the bodies of both,
    and the sorts of the variables left."""

    positive: Checked
    negative: Checked
    action: ast.Atom
    head: ast.Atom
    body: tuple[ast.Condition, ...]
    sorts: tuple[tuple[str, tuple[str, ...]], ...]


# --- terms and substitutions ---------------------------------------------------

def _walk(term, s: dict):
    while isinstance(term, ast.Variable) and term.name in s:
        term = s[term.name]
    return term


def _occurs(name: str, term, s: dict) -> bool:
    term = _walk(term, s)
    if isinstance(term, ast.Variable):
        return term.name == name
    if isinstance(term, ast.BinaryOp):
        return _occurs(name, term.left, s) or _occurs(name, term.right, s)
    if isinstance(term, ast.Absolute):
        return _occurs(name, term.term, s)
    return False


def _unify(a, b, s: dict) -> dict | None:
    a, b = _walk(a, s), _walk(b, s)
    if isinstance(a, ast.Variable) and isinstance(b, ast.Variable) and a.name == b.name:
        return s
    if isinstance(a, ast.Variable) or isinstance(b, ast.Variable):
        # Bind the second law's (renamed) variable, so the first law's names remain.
        if isinstance(b, ast.Variable) and (b.name.endswith(RENAMED) or not isinstance(a, ast.Variable)):
            var, other = b, a
        else:
            var, other = a, b
        if _occurs(var.name, other, s):
            return None
        return {**s, var.name: other}
    if isinstance(a, ast.Constant) and isinstance(b, ast.Constant):
        return s if a.name == b.name else None
    if isinstance(a, ast.Integer) and isinstance(b, ast.Integer):
        return s if a.value == b.value else None
    if isinstance(a, ast.BinaryOp) and isinstance(b, ast.BinaryOp) and a.op == b.op:
        s = _unify(a.left, b.left, s)
        return None if s is None else _unify(a.right, b.right, s)
    if isinstance(a, ast.Absolute) and isinstance(b, ast.Absolute):
        return _unify(a.term, b.term, s)
    return None  # different kinds of term, or arithmetic we do not evaluate: no claim


def _unify_atoms(a: ast.Atom, b: ast.Atom, s: dict) -> dict | None:
    if a.name != b.name or len(a.args) != len(b.args):
        return None
    for x, y in zip(a.args, b.args):
        s = _unify(x, y, s)
        if s is None:
            return None
    return s


def substitute(node, s: dict):
    """A term, atom, literal or comparison with the substitution applied."""
    def bound(n):
        if type(n) is not ast.Variable:
            return n
        found = _walk(n, s)
        return found if found is n else substitute(found, s)
    return ast.transform(node, bound)


def rename(node, suffix: str):
    """The node with ``suffix`` added to every variable's name."""
    return ast.transform(node, lambda n: replace(n, name=n.name + suffix) if type(n) is ast.Variable else n)


# --- W201 ---------------------------------------------------------------------

def conflicts(model: Model) -> list[Conflict]:
    """The pairs of causal laws of one action that may cause l and -l at once."""
    groups: dict[tuple[str, str], list[Checked]] = {}
    for checked in model.causal_laws:
        node = checked.node
        groups.setdefault((node.action.name, node.head.atom.name), []).append(checked)
    found = []
    for group in groups.values():
        positives = [c for c in group if not c.node.head.negated]
        negatives = [c for c in group if c.node.head.negated]
        for p in positives:
            for n in negatives:
                conflict = _pair(p, n, model.signature)
                if conflict is not None:
                    found.append(conflict)
    return found


def _pair(p: Checked, n: Checked, sig: Signature) -> Conflict | None:
    a, b = p.node, n.node
    b_action, b_head = rename(b.action, RENAMED), rename(b.head.atom, RENAMED)
    s = _unify_atoms(a.action, b_action, {})
    s = None if s is None else _unify_atoms(a.head.atom, b_head, s)
    if s is None:
        return None
    body = tuple(substitute(c, s) for c in a.body) + tuple(substitute(rename(c, RENAMED), s) for c in b.body)
    if _contradictory(body):
        return None
    sorts: dict[str, set[str]] = {}
    for name, names in p.sorts + tuple((v + RENAMED, ss) for v, ss in n.sorts):
        target = _walk(ast.Variable(None, name), s)
        if isinstance(target, ast.Variable):
            sorts.setdefault(target.name, set()).update(names)
        elif isinstance(target, (ast.Constant, ast.Integer)):
            value = target.name if isinstance(target, ast.Constant) else target.value
            if not all(value in sig.members(sort) for sort in names):
                return None
    for names in sorts.values():
        if not sig.compatible(frozenset(names)):
            return None
    return Conflict(p, n, substitute(a.action, s), substitute(a.head.atom, s), body,
                    tuple(sorted((v, tuple(sorted(ss))) for v, ss in sorts.items())))


def _contradictory(body) -> bool:
    literals = {(term_text(c.atom), c.negated) for c in body if isinstance(c, ast.Literal)}
    if any((atom, not negated) in literals for atom, negated in literals):
        return True
    for c in body:
        if isinstance(c, ast.Comparison):
            left, right = c.left, c.right
            if isinstance(left, ast.Variable) and isinstance(right, ast.Variable) \
                    and left.name == right.name and c.op in ("!=", "<", ">"):
                return True
            if isinstance(left, (ast.Constant, ast.Integer)) and isinstance(right, (ast.Constant, ast.Integer)):
                if not _compare(c.op, _value(left), _value(right)):
                    return True
    return False


def _value(term):
    return term.value if isinstance(term, ast.Integer) else term.name


def _compare(op: str, x, y) -> bool:
    if op in ("=", "!="):
        return (x == y) == (op == "=")
    if type(x) is not type(y):  # clingo orders integers before symbols
        x, y = (0, x) if isinstance(x, int) else (1, x), (0, y) if isinstance(y, int) else (1, y)
    return {"<": x < y, "<=": x <= y, ">": x > y, ">=": x >= y}[op]


def report_conflict(conflict: Conflict, diagnostics: Diagnostics) -> None:
    p, n = conflict.positive.node, conflict.negative.node
    head = term_text(conflict.head)
    diagnostics.report("conflicting-effects", n.span,
                       f"`{term_text(conflict.action)}` can cause both `{head}` (line {p.span.line}) and "
                       f"`-{head}` (this law) in the same transition: the transition then has no successor state",
                       help="make the two laws' conditions exclusive, or drop one of them")


# --- W202 ---------------------------------------------------------------------

LAWS = (ast.CausalLaw, ast.StateConstraint, ast.Impossible, ast.Constraint, ast.CrRule,
        ast.Default, ast.Goal)


def check_singletons(document: ast.Document, signature: Signature, diagnostics: Diagnostics) -> None:
    """W202 on every law and goal of a document.

    AL has no anonymous variable, so a single occurrence is normal where it reads
    "any" or "some": an argument of the action of a causal law or executability
    condition (the other arguments do not matter), a positive body literal or
    goal literal ("for some"), a negative literal of a `false if` constraint
    (`false if -f(X).`: f holds for every X), and the head of a CR rule (it may
    assume any value). Anywhere else, a variable seen once is reported: in a head it makes
    the law hold for every value, in a negative literal the condition holds in
    almost every state, in a sort literal it only says the sort has a member, in
    an exception it defeats the default for any value.
    """
    for item in document.items:
        if isinstance(item, LAWS):
            _singletons(item, signature, diagnostics)


def _occurrences(item):
    """(variable, where) for every variable occurrence of a law."""
    if isinstance(item, ast.CausalLaw):
        yield from ((v, "action") for v in ast.variables(item.action))
    if isinstance(item, ast.Impossible):
        for atom in item.actions:
            yield from ((v, "action") for v in ast.variables(atom))
    if isinstance(item, (ast.CausalLaw, ast.StateConstraint, ast.Default)):
        yield from ((v, "head") for v in ast.variables(item.head))
    if isinstance(item, ast.CrRule):
        yield from ((v, "cr-head") for v in ast.variables(item.head))
    for condition in item.body:
        if isinstance(condition, ast.Comparison):
            where = "comparison"
        elif isinstance(condition, ast.Naf) or condition.negated:
            where = "negative"
        else:
            where = "positive"
        yield from ((v, (where, condition)) for v in ast.variables(condition))
    for literal in getattr(item, "unless", ()):
        yield from ((v, ("unless", literal)) for v in ast.variables(literal))


def _singletons(item, signature: Signature, diagnostics: Diagnostics) -> None:
    seen: dict[str, list] = {}
    for variable, where in _occurrences(item):
        seen.setdefault(variable.name, []).append((variable, where))
    for name, found in seen.items():
        if len(found) != 1 or ast.is_anonymous(name):   # `_` says it occurs once
            continue
        variable, where = found[0]
        kind, condition = where if isinstance(where, tuple) else (where, None)
        if kind in ("action", "cr-head", "comparison"):  # comparisons: the checker's C112
            continue
        if kind == "positive" and condition.atom.name not in signature.sorts:
            continue
        if kind == "negative" and isinstance(item, ast.Constraint):
            continue  # `false if -f(X).` says f holds for every X
        if kind == "head":
            why = "it occurs only in the head, so the law holds for every value of it"
        elif kind == "negative":
            why = (f"it occurs only in `{_text(condition)}`, which holds when the atom is false for "
                   "some value of it: in almost every state")
        elif kind == "positive":
            why = f"it occurs only in `{_text(condition)}`, which then says only that the sort has a member"
        else:
            why = "it occurs only in the exception, which then defeats the default if it may hold for any value"
        others = [n for n in seen if n != name]
        diagnostics.report("singleton-variable", variable.span,
                           f"the variable `{name}` occurs only once in this law: {why}",
                           help=suggest(name, others) or "if it is a typo, write the variable meant")


def _text(literal) -> str:
    if isinstance(literal, ast.Naf):
        return "not " + _text(literal.literal)
    return ("-" if literal.negated else "") + term_text(literal.atom)
