"""The abstract syntax of AL files, as the parser produces it.

Nodes are frozen, slotted dataclasses with the span first; change one with
``dataclasses.replace``. The grammar of the tree:

    Document      -> path, items: Item*
    Item          -> SortDecl | RangeSort | ObjectDecl | SignatureDecl
                   | CausalLaw | StateConstraint | Impossible
                   | InitialFact | Observation | Happening | Goal
    SortDecl      -> names: Ident+, parents: Ident*       (no parents: root sorts)
    RangeSort     -> name: Ident, low: int, high: int
    ObjectDecl    -> names: Ident+, sort: Ident
    SignatureDecl -> kind: static|basic|defined|agent|exogenous, name: Ident, args: Ident*
    CausalLaw     -> action: Atom, head: Literal, body: Condition*
    StateConstraint -> head: Literal, body: Condition*    (also static facts and rules)
    Impossible    -> actions: Atom+, body: Condition*
    Constraint    -> body: Condition+                     (`false if body.`)
    CrRule        -> name: Ident, initially: bool, head: Literal, body: Condition*
    Default       -> name: Ident, initially: bool, head: Literal, body: Condition*,
                     unless: Literal*, plain: bool  (plain: no CR rule of its own)
    Preference    -> preferred: Ident, over: Ident
    InitialFact   -> literal: Literal
    Observation   -> atom: Atom, value: bool, step: int
    Happening     -> atom: Atom, step: int
    Goal          -> body: Condition+
    Condition     -> Literal | Naf | Comparison
    Literal       -> atom: Atom, negated: bool
    Naf           -> literal: Literal                     (`not l`: default negation)
    Comparison    -> op, left: Term, right: Term
    Atom          -> name, args: Term*
    Term          -> Variable | Constant | Integer | BinaryOp
"""

from __future__ import annotations

import re
from dataclasses import dataclass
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


Term = Union[Variable, Constant, Integer, BinaryOp]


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


@dataclass(frozen=True, slots=True)
class Preference:
    span: Span
    preferred: Ident
    over: Ident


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


Law = Union[CausalLaw, StateConstraint, Impossible, Constraint, CrRule, Default, Preference]
Item = Union[
    SortDecl, RangeSort, ObjectDecl, SignatureDecl, CausalLaw, StateConstraint,
    Impossible, Constraint, CrRule, Default, Preference, InitialFact, Observation,
    Happening, Goal,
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
        elif isinstance(node, Atom):
            waiting.extend(reversed(node.args))
        elif isinstance(node, Literal):
            waiting.append(node.atom)
        elif isinstance(node, Naf):
            waiting.append(node.literal)
    return found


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
