"""The last look at a program before clingo gets it: it may hold only the kinds of
statement that alc writes.

alc writes rules (with `#count` aggregates), `#program`, `#external`, `#show`,
`#project` of atoms, `#minimize` and `#heuristic`, and comments. Anything else in
a text handed to clingo came from somewhere else: a file name or comment that
escaped its comment (issue 14), a tampered `.lp` that the runtime loads, a bug.
Most of all, `#script` runs code and `#include` reads a file, and clingo's
parser reads an included file as it parses, so ``check`` refuses `#include`
before clingo sees it.

Every directive of clingo's language is a `#` followed at once by its keyword
(clingo's lexer has no other spelling: `# include` and `#INCLUDE` are errors),
so a text in which every `#` is followed by a keyword that alc writes holds no
other directive, wherever the `#` stands (code, comment or string): that text
is accepted on the spot. A text that has another keyword after a `#`, even in a
comment (a file named `#script.al`), or a character that is not ASCII, is parsed
by clingo (``clingo.ast.parse_string``), which says exactly what each statement
is. Either way each distinct text is checked once (a planner, and a robot that
replans, gives clingo the same texts again and again).

This module imports only clingo: the runtime uses it and does not import the
compiler.
"""

from __future__ import annotations

import re
import threading

import clingo
import clingo.ast

from alc.ast import position
from alc.errors import AlcError

WRITTEN = frozenset({"program", "external", "show", "project", "minimize", "heuristic", "count"})
_KIND = clingo.ast.ASTType
ALLOWED = frozenset({_KIND.Rule, _KIND.Program, _KIND.External, _KIND.ShowSignature,
                     _KIND.ShowTerm, _KIND.ProjectAtom, _KIND.Minimize, _KIND.Heuristic}
                    | ({_KIND.Comment} if hasattr(_KIND, "Comment") else set()))
_SPELLED = {"Script": "#script", "Definition": "#const", "Defined": "#defined", "Edge": "#edge",
            "TheoryDefinition": "#theory", "ProjectSignature": "#project of a signature"}
_DIRECTIVE = re.compile(r"#([A-Za-z_]*)")
_SURROGATE = re.compile("[\ud800-\udfff]")
_LOCATION = re.compile(r"^<string>:(\d+):(\d+)")
# Spelled as long as `#include`, so that positions stay, and an error to clingo's lexer.
_INCLUDE, _NOT_INCLUDE = "#include", "#inclxde"


class Refused(AlcError):
    """A program holds what alc never writes. ``line`` and ``column`` (1-based) are
    in the program's text, where known."""

    def __init__(self, what: str, line: int | None = None, column: int | None = None):
        where = f" at line {line}, column {column} of the program" if line is not None else ""
        super().__init__(f"{what}{where}")
        self.what, self.line, self.column = what, line, column


def check(text: str) -> None:
    """Refuse (raise ``Refused``) a program text that holds a NUL (clingo would read
    it only up to there), a lone surrogate (which cannot be given to clingo), or a
    statement that alc does not write; pass a text that holds none."""
    key = (hash(text), len(text))
    with _LOCK:
        if _CHECKED.pop(key, False):
            _CHECKED[key] = True
            return
    _check(text)
    with _LOCK:
        _CHECKED[key] = True
        while len(_CHECKED) > _SIZE:
            del _CHECKED[next(iter(_CHECKED))]


def _check(text: str) -> None:
    nul = text.find("\x00")
    if nul >= 0:
        raise Refused("a NUL character, up to which clingo would read the program", *position(text, nul))
    ascii = text.isascii()
    if not ascii:
        surrogate = _SURROGATE.search(text)
        if surrogate is not None:
            raise Refused("a lone surrogate, which is not text", *position(text, surrogate.start()))
    if ascii and WRITTEN.issuperset(_DIRECTIVE.findall(text)):
        return
    _check_statements(text)


def _check_statements(text: str) -> None:
    """clingo's own parse of the text: every statement of a kind alc writes. The
    text parsed is ``text`` with each `#include` made `#inclxde` (an error where it
    is a directive: clingo would read the file) and each character beyond ASCII a
    `?` (clingo reports a stray one by its first byte, which its Python logger
    cannot decode, and stops the interpreter); neither changes what a statement is,
    nor where it stands."""
    safe = text.replace(_INCLUDE, _NOT_INCLUDE).encode("ascii", "replace").decode("ascii")
    messages: list[str] = []
    found: list[clingo.ast.AST] = []

    def keep(statement: clingo.ast.AST) -> None:
        if statement.ast_type not in ALLOWED and not found:
            found.append(statement)

    try:
        clingo.ast.parse_string(safe, keep, logger=lambda code, message: messages.append(message),
                                message_limit=20)
    except RuntimeError:
        first = messages[0].strip() if messages else "syntax error"
        where = _LOCATION.match(first)
        at = (int(where[1]), int(where[2])) if where else (None, None)
        if _NOT_INCLUDE in first:
            raise Refused("an `#include`", *at) from None
        raise Refused(f"what clingo cannot parse ({first})", *at) from None
    if found:
        statement = found[0]
        name = str(statement.ast_type).rsplit(".", 1)[-1]
        begin = statement.location.begin
        raise Refused(f"a `{_SPELLED.get(name, name)}` statement", begin.line, begin.column)


# The texts checked and passed, by hash and length (Python's hash of a str is
# keyed anew in each process, so no one can make a text that passes for another),
# the last used last; the language server lints in a thread.
_CHECKED: dict[tuple[int, int], bool] = {}
_SIZE = 64
_LOCK = threading.Lock()
