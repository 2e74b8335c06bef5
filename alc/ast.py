"""The abstract syntax of AL files, as the parser produces it.

Nodes are frozen, slotted dataclasses with the span first; change one with
``dataclasses.replace``. The grammar of the tree:

    Document      -> path, items: Item*
    Item          -> SortDecl | RangeSort | ObjectDecl | SignatureDecl
                   | CausalLaw | StateConstraint | Impossible | Constraint
                   | CrRule | Default | Preference | DefaultException
                   | InitialFact | Observation | Happening | Goal
    SortDecl      -> names: Ident+, parents: Ident*       (no parents: root sorts)
    RangeSort     -> name: Ident, low: int, high: int
    ObjectDecl    -> names: Ident+, sort: Ident
    SignatureDecl -> kind: static|basic|defined|agent|exogenous, name: Ident, args: Ident*
    CausalLaw     -> action: Atom, head: Literal, body: Condition*
    StateConstraint -> head: Literal, body: Condition*    (also static facts and rules)
    Impossible    -> actions: Atom+, body: Condition*
    Constraint    -> body: Condition+                     (`false if body.`)
    CrRule        -> name: Ident, initially: bool, head: Literal, body: Condition*,
                     params: Term*            (`name(X, Y): ...`: its instances' names)
    Default       -> name: Ident, initially: bool, head: Literal, body: Condition*,
                     unless: Literal*, plain: bool, params: Term*
                     (plain: no CR rule of its own)
    Preference    -> preferred: Ident, over: Ident
    DefaultException -> instance: Atom, body: Condition*  (`except d(a) if body.`)
    InitialFact   -> literal: Literal
    Observation   -> atom: Atom, value: bool, step: int
    Happening     -> atom: Atom, step: int
    Goal          -> body: Condition+
    Condition     -> Literal | Naf | Comparison
    Literal       -> atom: Atom, negated: bool
    Naf           -> literal: Literal                     (`not l`: default negation)
    Comparison    -> op, left: Term, right: Term
    Atom          -> name, args: Term*
    Term          -> Variable | Constant | Integer | BinaryOp | FunctionTerm
"""

from __future__ import annotations

import re
from dataclasses import dataclass, replace
from functools import lru_cache
from typing import Union


@dataclass(frozen=True, slots=True)
class Span:
    """A region of a source file: 1-based lines and columns, end exclusive."""

    path: str
    line: int
    column: int
    end_line: int
    end_column: int

    def __str__(self) -> str:
        return f"{self.path}:{self.line}:{self.column}"


# Where a line ends, for the parser, the diagnostics and the language server alike:
# as the Language Server Protocol counts lines, not as str.splitlines, which also
# ends one at \f, \v, \x1c-\x1e, U+0085, U+2028 and U+2029 (which AL's comments
# may hold, and which Lark does not count).
LINE_END = re.compile(r"\r\n|\r|\n")
_LONE_CR = re.compile(r"\r(?!\n)")
# The comments of grammar/al.lark, in a text whose line ends are \n (``lexable``).
COMMENT = re.compile(r"%\*(?:.|\n)*?\*%|%[^\n]*")
BOM = "\ufeff"


@lru_cache(maxsize=8)
def source_lines(text: str) -> tuple[str, ...]:
    """A source's lines, split once per text: lowering quotes every statement and
    printing quotes every diagnostic's line, and splitting the file for each made
    both quadratic in its size (printing 600 diagnostics of a large file took half
    a second). A line ends at \n, \r\n or a lone \r (``LINE_END``)."""
    lines = LINE_END.split(text)
    if lines[-1] == "":
        lines.pop()
    return tuple(lines)


def lexable(text: str) -> str:
    """The text as the parser reads it: each lone \r a \n (so that a file with
    old Mac line ends, or a comment with a \r in it, has its lines where an editor
    shows them, which the lexer, counting \n, then agrees with) and a byte order
    mark at the start a space. Each is one character for one, so that every offset,
    line and column stays that of ``text``."""
    if text.startswith(BOM):
        text = " " + text[1:]
    return _LONE_CR.sub("\n", text) if "\r" in text else text


def file_name(path: str) -> str:
    """The last component of a source path, with either separator: what compiled
    programs, manifests and messages name a file by, wherever it was read from."""
    return path.replace("\\", "/").rsplit("/", 1)[-1]


@dataclass(frozen=True, slots=True)
class Ident:
    span: Span
    name: str


@dataclass(frozen=True, slots=True)
class Variable:
    span: Span
    name: str


# `_` in a statement, each occurrence a variable of its own: the checks name them
# apart (``named_apart``) as `_V1`, `_V2`, ..., which clingo reads as variables and
# no AL variable can be (they start with an upper-case letter).
ANONYMOUS = "_"
ANONYMOUS_PREFIX = "_V"


def is_anonymous(name: str) -> bool:
    """Whether a variable's name is an anonymous variable's, named apart or not."""
    return name.startswith("_")


def shown(name: str) -> str:
    """A variable's name as its statement writes it: `_` for an anonymous one."""
    return ANONYMOUS if is_anonymous(name) else name


@dataclass(frozen=True, slots=True)
class Constant:
    span: Span
    name: str


@dataclass(frozen=True, slots=True)
class Integer:
    span: Span
    value: int


@dataclass(frozen=True, slots=True)
class BinaryOp:
    span: Span
    op: str
    left: Term
    right: Term


@dataclass(frozen=True, slots=True)
class FunctionTerm:
    """`f(t1, .., tn)` where an argument belongs: parsed only for the checks to
    refuse it (C154), as AL's arguments are objects, integers and variables."""

    span: Span
    name: str
    args: tuple[Term, ...]


Term = Union[Variable, Constant, Integer, BinaryOp, FunctionTerm]


@dataclass(frozen=True, slots=True)
class Atom:
    span: Span
    name: str
    args: tuple[Term, ...]


@dataclass(frozen=True, slots=True)
class Literal:
    span: Span
    atom: Atom
    negated: bool


@dataclass(frozen=True, slots=True)
class Comparison:
    span: Span
    op: str
    left: Term
    right: Term


@dataclass(frozen=True, slots=True)
class Naf:
    """`not l`, default negation: the condition holds where ``l`` is not known to
    hold. Only statics and sorts keep it after the checks; on a fluent it is the
    complement of ``l`` (every state is complete), as ``alc.check`` rewrites it."""

    span: Span
    literal: Literal


Condition = Union[Literal, Naf, Comparison]


@dataclass(frozen=True, slots=True)
class SortDecl:
    span: Span
    names: tuple[Ident, ...]
    parents: tuple[Ident, ...]


@dataclass(frozen=True, slots=True)
class RangeSort:
    span: Span
    name: Ident
    low: int
    high: int


@dataclass(frozen=True, slots=True)
class ObjectDecl:
    span: Span
    names: tuple[Ident, ...]
    sort: Ident


@dataclass(frozen=True, slots=True)
class SignatureDecl:
    span: Span
    kind: str
    name: Ident
    args: tuple[Ident, ...]


@dataclass(frozen=True, slots=True)
class CausalLaw:
    span: Span
    action: Atom
    head: Literal
    body: tuple[Condition, ...]


@dataclass(frozen=True, slots=True)
class StateConstraint:
    span: Span
    head: Literal
    body: tuple[Condition, ...]


@dataclass(frozen=True, slots=True)
class Impossible:
    span: Span
    actions: tuple[Atom, ...]
    body: tuple[Condition, ...]


@dataclass(frozen=True, slots=True)
class Constraint:
    span: Span
    body: tuple[Condition, ...]


@dataclass(frozen=True, slots=True)
class CrRule:
    """A consistency-restoring rule `name: head :+ body.`, applied only to restore
    consistency, as few times as possible."""

    span: Span
    name: Ident
    initially: bool
    head: Literal
    body: tuple[Condition, ...]
    params: tuple[Term, ...] = ()


@dataclass(frozen=True, slots=True)
class Default:
    """`name: head if body unless e1 unless e2.`: the head holds when the body does,
    unless its complement is known or an exception may hold; it may also be
    assumed not to hold, at a cost (its CR rule). `plain name: ...` is the
    textbook's default, defeated by its exceptions only."""

    span: Span
    name: Ident
    initially: bool
    head: Literal
    body: tuple[Condition, ...]
    unless: tuple[Literal, ...]
    plain: bool = False
    params: tuple[Term, ...] = ()


@dataclass(frozen=True, slots=True)
class Preference:
    span: Span
    preferred: Ident
    over: Ident


@dataclass(frozen=True, slots=True)
class DefaultException:
    """`except d(t1, .., tn) if body.`: the default d does not apply to the instance
    (its name over the variables of its head and body, in order) where the body
    holds: the textbook's `ab(d(t1, .., tn)) :- body.`"""

    span: Span
    instance: Atom
    body: tuple[Condition, ...]


@dataclass(frozen=True, slots=True)
class InitialFact:
    span: Span
    literal: Literal


@dataclass(frozen=True, slots=True)
class Observation:
    span: Span
    atom: Atom
    value: bool
    step: int


@dataclass(frozen=True, slots=True)
class Happening:
    span: Span
    atom: Atom
    step: int


@dataclass(frozen=True, slots=True)
class Goal:
    span: Span
    body: tuple[Condition, ...]


Law = Union[CausalLaw, StateConstraint, Impossible, Constraint, CrRule, Default, Preference,
            DefaultException]
Item = Union[
    SortDecl, RangeSort, ObjectDecl, SignatureDecl, CausalLaw, StateConstraint,
    Impossible, Constraint, CrRule, Default, Preference, DefaultException, InitialFact,
    Observation, Happening, Goal,
]

SCENARIO_ITEMS = (InitialFact, Observation, Happening, Goal)


@dataclass(frozen=True, slots=True)
class Document:
    """One parsed file; ``text`` is kept so diagnostics can quote it."""

    path: str
    text: str
    items: tuple[Item, ...]


def variables(node) -> list[Variable]:
    """Every variable occurrence below a term, atom, literal or comparison, in order
    (with a stack of its own: a sum of 1,000 terms is 1,000 operations deep)."""
    found: list[Variable] = []
    waiting = [node]
    while waiting:
        node = waiting.pop()
        if isinstance(node, Variable):
            found.append(node)
        elif isinstance(node, (BinaryOp, Comparison)):
            waiting += (node.right, node.left)
        elif isinstance(node, (Atom, FunctionTerm)):
            waiting.extend(reversed(node.args))
        elif isinstance(node, Literal):
            waiting.append(node.atom)
        elif isinstance(node, Naf):
            waiting.append(node.literal)
    return found


def instance_variables(node) -> list[str]:
    """The variables that name one ground instance of a default or CR rule: those
    of its head and body, in order, but not the anonymous ones, whose values the
    instance leaves open (one instance of `d: p(X) if q(X, _).` for each X, as the
    textbook's d(X)). A rule named `d(Y, X): ...` gives them in its own order (the
    checks see that they are the same variables)."""
    if node.params:
        return [p.name for p in node.params]
    return list(dict.fromkeys(v.name for part in (node.head, *node.body) for v in variables(part)
                              if not is_anonymous(v.name)))


def named_apart(item):
    """The statement with each anonymous variable `_` renamed `_V1`, `_V2`, ...
    in order: the checks then infer a sort for each, and the program has a
    variable for each. The statement itself where it has none, or where a term
    nests deeper than the checks allow (C138), which this walk would recurse into."""
    parts = _parts(item)
    if not any(v.name == ANONYMOUS for part in parts for v in variables(part)):
        return item
    if any(depth(term) > 100 for part in parts for term in _terms(part)):
        return item
    count = 0

    def rename(node):
        nonlocal count
        if isinstance(node, Variable):
            if node.name != ANONYMOUS:
                return node
            count += 1
            return Variable(node.span, f"{ANONYMOUS_PREFIX}{count}")
        if isinstance(node, tuple):
            return tuple(rename(child) for child in node)
        if not hasattr(node, "__dataclass_fields__") or isinstance(node, (Span, Ident)):
            return node
        changed = {name: rename(getattr(node, name)) for name in node.__dataclass_fields__ if name != "span"}
        if all(changed[name] is getattr(node, name) for name in changed):
            return node
        return replace(node, **changed)

    return rename(item)


def _parts(item) -> list:
    """The atoms, literals and conditions of a statement, one level down."""
    found = []
    for name in getattr(item, "__dataclass_fields__", ()):
        value = getattr(item, name)
        for child in value if isinstance(value, tuple) else (value,):
            if isinstance(child, (Atom, Literal, Naf, Comparison)):
                found.append(child)
    return found


def _terms(part) -> list:
    if isinstance(part, Naf):
        part = part.literal
    if isinstance(part, Literal):
        part = part.atom
    if isinstance(part, Atom):
        return list(part.args)
    return [part.left, part.right]


def depth(term) -> int:
    """How deep the operations of a term nest: 0 for a variable, a constant or an
    integer, 1 for `X+1`."""
    deepest, waiting = 0, [(term, 1)]
    while waiting:
        node, level = waiting.pop()
        if isinstance(node, BinaryOp):
            deepest = max(deepest, level)
            waiting += ((node.left, level + 1), (node.right, level + 1))
    return deepest
