"""The abstract syntax of AL files, as the parser produces it.

Nodes are frozen, slotted dataclasses with the span first; change one with
``dataclasses.replace``. The grammar of the tree:

    Document      -> path, items: Item*
    Item          -> SortDecl | RangeSort | ObjectDecl | SignatureDecl
                   | CausalLaw | StateConstraint | Impossible | Constraint
                   | CrRule | Default | Preference | DefaultException
                   | InitialFact | Observation | Happening | Goal
    SortDecl      -> names: Ident+, parents: Ident*       (no parents: root sorts)
    RangeSort     -> name: Ident, low: int, high: int, parents: Ident*
    ObjectDecl    -> names: Ident+, sort: Ident
    SignatureDecl -> kind: static|basic|defined|agent|exogenous, name: Ident, args: Ident*,
                     value: Ident?                        (a functional fluent's value sort)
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
    Term          -> Variable | Constant | Integer | BinaryOp | Absolute | FunctionTerm
    BinaryOp      -> op: + - * / \\, left: Term, right: Term
    Absolute      -> term: Term                          (`|t|`)
    FunctionTerm  -> name, args: Term*                   (parsed for the checks to refuse, C157)

``walk`` (every node below one, in order) and ``transform`` (a node rebuilt
bottom up) are the one traversal: passes filter ``walk`` by node type, or give
``transform`` a function of one node, rather than write their own recursion.
"""

from __future__ import annotations

import dataclasses
import operator
import re
from dataclasses import dataclass
from functools import lru_cache
from typing import Any, Callable, Iterator, Union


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


def position(text: str | bytes, offset: int) -> tuple[int, int]:
    """The 1-based line and column of ``offset`` in ``text`` (a str, or bytes where
    the column counts bytes), lines ending at \n: in a text as ``lexable`` gives
    it, where the language server's lines end too."""
    if isinstance(text, bytes):
        return text.count(b"\n", 0, offset) + 1, offset - text.rfind(b"\n", 0, offset)
    return text.count("\n", 0, offset) + 1, offset - text.rfind("\n", 0, offset)


def span_at(path: str, text: str | bytes, offset: int, length: int = 1) -> Span:
    """The span of ``length`` characters (at least one) from ``offset`` in ``text``, on its line."""
    line, column = position(text, offset)
    return Span(path, line, column, line, column + max(1, length))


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
class Absolute:
    """`|term|`, the absolute value."""

    span: Span
    term: Term




@dataclass(frozen=True, slots=True)
class FunctionTerm:
    """`f(t1, .., tn)` where an argument belongs: parsed only for the checks to
    refuse it (C157), as AL's arguments are objects, integers and variables."""

    span: Span
    name: str
    args: tuple[Term, ...]


Term = Union[Variable, Constant, Integer, BinaryOp, Absolute, FunctionTerm]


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
    parents: tuple[Ident, ...] = ()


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
    value: Ident | None = None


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


def walk(node: Any) -> Iterator[Any]:
    """The node and every node below it, depth first, each before its children
    and children in field order. Any dataclass is a node (an AST node, a
    diagnostic) but a ``Span``, which is a place, not a part; a tuple field's
    nodes are children one by one. With a stack of its own, not recursion: a sum
    of 1,000 terms is 1,000 operations deep."""
    waiting = [node]
    pop, push, extend = waiting.pop, waiting.append, waiting.extend
    while waiting:
        node = pop()
        yield node
        names = _CHILDREN.get(type(node))
        if names is None:
            names = _children(type(node))
        for name in names:
            value = getattr(node, name)
            if type(value) is tuple:
                extend(reversed(value))
            elif value is not None:
                push(value)


def transform(node: Any, function: Callable[[Any], Any]) -> Any:
    """The node rebuilt bottom up: ``function`` is given every node below it, and
    every ``Span``, once their own parts are rebuilt, and returns what stands in
    its place (the node itself to keep it). A node none of whose parts changed is
    kept, not copied. Any dataclass is a node, as for ``walk``; a tuple of nodes
    gives a tuple. With a stack of its own, not recursion."""
    done: list[Any] = []
    waiting: list[tuple[Any, bool]] = [(node, False)]
    pop, push = waiting.pop, waiting.append
    while waiting:
        current, ready = pop()
        kind = type(current)
        if kind is tuple:
            if not ready:
                push((current, True))
                waiting.extend([(v, False) for v in reversed(current)])
                continue
            count = len(current)
            parts = done[len(done) - count:]
            del done[len(done) - count:]
            done.append(current if all(map(operator.is_, parts, current)) else tuple(parts))
            continue
        if kind is Span:
            done.append(function(current))
            continue
        layout = _LAYOUT.get(kind)
        if layout is None:
            layout = _layout(kind)
        if layout is _VALUE:
            done.append(current)
            continue
        nodes, places, spans = layout
        if nodes and not ready:
            push((current, True))
            waiting.extend([(getattr(current, name), False) for name in reversed(nodes)])
            continue
        values = list(map(current.__getattribute__, _fields(kind)))
        changed = False
        if nodes:
            count = len(nodes)
            parts = done[len(done) - count:]
            del done[len(done) - count:]
            for index, part in zip(places, parts):
                if part is not values[index]:
                    values[index], changed = part, True
        for index in spans:
            value = values[index]
            if value is not None:
                moved = function(value)
                if moved is not value:
                    values[index], changed = moved, True
        done.append(function(kind(*values) if changed else current))
    return done[0]


def variables(node: Any) -> list[Variable]:
    """Every variable occurrence below a term, atom, literal or comparison, in order."""
    return [n for n in walk(node) if type(n) is Variable]


def operands(term: Any) -> tuple[Term, ...]:
    """The terms an operation applies to: both sides of a BinaryOp, the one of an
    Absolute; none for anything else."""
    if isinstance(term, BinaryOp):
        return term.left, term.right
    if isinstance(term, Absolute):
        return (term.term,)
    return ()


OPERATIONS = (BinaryOp, Absolute)


_FIELDS: dict[type, tuple[str, ...]] = {}
_CHILDREN: dict[type, tuple[str, ...]] = {}
# A field whose annotation names only these holds no node (a Span is a place).
_PLAIN = frozenset({"str", "int", "bool", "float", "None", "Optional", "Span"})


def _fields(kind: type) -> tuple[str, ...]:
    """The field names of a dataclass (none for a Span, or anything else), found once per type."""
    names = _FIELDS.get(kind)
    if names is None:
        names = _FIELDS[kind] = (tuple(f.name for f in dataclasses.fields(kind))
                                 if dataclasses.is_dataclass(kind) and kind is not Span else ())
    return names


def _children(kind: type) -> tuple[str, ...]:
    """The fields of a dataclass that may hold nodes, last first (``walk`` stacks
    them): those whose annotation is not only plain values and spans."""
    names = _CHILDREN.get(kind)
    if names is None:
        fields = dataclasses.fields(kind) if dataclasses.is_dataclass(kind) and kind is not Span else ()
        names = _CHILDREN[kind] = tuple(f.name for f in reversed(fields) if _may_hold_nodes(f.type))
    return names


def _may_hold_nodes(annotation: Any) -> bool:
    """Whether a field so annotated may hold a node: its annotation is a string
    (``from __future__ import annotations``) or a type, other than plain values
    and spans."""
    if isinstance(annotation, str):
        return not set(re.findall(r"\w+", annotation)) <= _PLAIN
    return annotation not in (str, int, bool, float, Span, type(None))


_Layout = tuple[tuple[str, ...], tuple[int, ...], tuple[int, ...]]
_VALUE: _Layout = ((), (), ())   # the layout of what is not a node: a plain value
_LAYOUT: dict[type, _Layout] = {}


def _layout(kind: type) -> _Layout:
    """For ``transform``: the names and places of a dataclass's fields that may
    hold nodes, and the places of those that hold a span; ``_VALUE`` for anything
    that is not a dataclass."""
    layout = _LAYOUT.get(kind)
    if layout is None:
        if not dataclasses.is_dataclass(kind):
            layout = _VALUE
        elif kind is Span:
            layout = ((), (), ())   # a leaf that ``transform`` hands to its function
        else:
            fields = dataclasses.fields(kind)
            holding = set(_children(kind))
            layout = (tuple(f.name for f in fields if f.name in holding),
                      tuple(i for i, f in enumerate(fields) if f.name in holding),
                      tuple(i for i, f in enumerate(fields)
                            if f.name not in holding and isinstance(f.type, str) and "Span" in f.type))
        _LAYOUT[kind] = layout
    return layout


def instance_variables(node: Any) -> list[str]:
    """The variables that name one ground instance of a default or CR rule: those
    of its head and body, in order, but not the anonymous ones, whose values the
    instance leaves open (one instance of `d: p(X) if q(X, _).` for each X, as the
    textbook's d(X)). A rule named `d(Y, X): ...` gives them in its own order (the
    checks see that they are the same variables)."""
    if node.params:
        return [p.name for p in node.params]
    return list(dict.fromkeys(v.name for part in (node.head, *node.body) for v in variables(part)
                              if not is_anonymous(v.name)))


def named_apart(item: Any) -> Any:
    """The statement with each anonymous variable `_` renamed `_V1`, `_V2`, ...
    in order: the checks then infer a sort for each, and the program has a
    variable for each. The statement itself where it has none."""
    if not any(type(n) is Variable and n.name == ANONYMOUS for n in walk(item)):
        return item
    count = 0

    def rename(node: Any) -> Any:
        nonlocal count
        if type(node) is not Variable or node.name != ANONYMOUS:
            return node
        count += 1
        return Variable(node.span, f"{ANONYMOUS_PREFIX}{count}")

    return transform(item, rename)


def depth(term: Any) -> int:
    """How deep the operations of a term nest: 0 for a variable, a constant or an
    integer, 1 for `X+1`."""
    deepest, waiting = 0, [(term, 1)]
    while waiting:
        node, level = waiting.pop()
        if isinstance(node, BinaryOp):
            deepest = max(deepest, level)
            waiting += ((node.left, level + 1), (node.right, level + 1))
        elif isinstance(node, Absolute):
            deepest = max(deepest, level)
            waiting.append((node.term, level + 1))
    return deepest
