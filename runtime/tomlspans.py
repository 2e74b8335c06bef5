"""Where each key and value of a TOML file is: tomllib reads the values but keeps
no positions, so this scanner walks the same text and records a ``Span`` per path.

A path is a tuple: ``("motion", "move", "p_fail")`` for a key of an inline table
under ``[motion]``, ``("exogenous", 0, "at", 1)`` for the second element of the
array ``at`` in the first ``[[exogenous]]`` table, ``("initial",)`` for a table's
header. ``spans[path]`` is ``(key_span, value_span)`` (the same span twice for an
array element or a header).

It reads the subset of TOML that world files need: bare keys, ``[table]`` and
``[[array-of-tables]]`` headers with bare names, one-line basic and literal
strings, numbers, booleans, arrays (over several lines, with comments) and
inline tables. Anything else (dotted or quoted keys, dotted table names,
multi-line strings) is refused with the position where it starts, so that no
value is ever left without a location. The scanner runs only on text tomllib has
already accepted, so it does not diagnose TOML syntax itself.
"""

from __future__ import annotations

import pathlib

from alc.ast import Span
from alc.errors import AlcError

Path = tuple
_BARE = set("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_-")
_SCALAR_END = set(" \t\r\n,]}#")


class Unsupported(AlcError):
    """A construct the scanner does not read, and where it starts."""

    def __init__(self, message: str, span: Span):
        super().__init__(message)
        self.span = span


def read_text(path: pathlib.Path, code: str, error: type) -> str:
    """The text of a TOML file an input names; where it cannot be read, ``error``
    (an exception taking a message and diagnostics) with one diagnostic ``code``."""
    try:
        return path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as failure:
        from alc.diagnostics import Diagnostics

        found = Diagnostics()
        found.report(code, None, f"cannot read {path}: {getattr(failure, 'strerror', None) or failure}")
        raise error(f"cannot read {path}", found.items) from None


class _Scanner:
    def __init__(self, text: str, path: str):
        self.text, self.path, self.i = text, path, 0
        self.starts = [0] + [n + 1 for n, c in enumerate(text) if c == "\n"]
        self.spans: dict[Path, tuple[Span, Span]] = {}

    def position(self, offset: int) -> tuple[int, int]:
        lo, hi = 0, len(self.starts) - 1
        while lo < hi:
            mid = (lo + hi + 1) // 2
            if self.starts[mid] <= offset:
                lo = mid
            else:
                hi = mid - 1
        return lo + 1, offset - self.starts[lo] + 1

    def span(self, start: int, end: int) -> Span:
        (line, column), (end_line, end_column) = self.position(start), self.position(end)
        return Span(self.path, line, column, end_line, end_column)

    def peek(self, n: int = 1) -> str:
        return self.text[self.i:self.i + n]

    def skip(self, newlines: bool) -> None:
        """Skip blanks and comments, and newlines if asked."""
        while self.i < len(self.text):
            c = self.text[self.i]
            if c in " \t" or (newlines and c in "\r\n"):
                self.i += 1
            elif c == "#":
                while self.i < len(self.text) and self.text[self.i] != "\n":
                    self.i += 1
            else:
                return

    def refuse(self, what: str) -> Unsupported:
        return Unsupported(f"{what} is not supported in a world file", self.span(self.i, self.i + 1))

    def name(self, what: str) -> tuple[str, int]:
        start = self.i
        while self.i < len(self.text) and self.text[self.i] in _BARE:
            self.i += 1
        if self.i == start or self.peek() in ("\"", "'"):
            self.i = start
            raise self.refuse(f"a quoted {what}")
        self.skip(False)
        if self.peek() == ".":
            raise self.refuse(f"a dotted {what}")
        return self.text[start:self.i].rstrip(" \t"), start

    def document(self) -> dict[Path, tuple[Span, Span]]:
        table: Path = ()
        counts: dict[str, int] = {}
        while True:
            self.skip(True)
            if self.i >= len(self.text):
                return self.spans
            start = self.i
            if self.peek(2) == "[[":
                self.i += 2
                self.skip(False)
                name, _ = self.name("table name")
                counts[name] = counts.get(name, -1) + 1
                table = (name, counts[name])
                self.i = self.text.index("]]", self.i) + 2
            elif self.peek() == "[":
                self.i += 1
                self.skip(False)
                name, _ = self.name("table name")
                table = (name,)
                self.i = self.text.index("]", self.i) + 1
            else:
                self.pair(table)
                continue
            header = self.span(start, self.i)
            self.spans[table] = (header, header)

    def pair(self, table: Path) -> None:
        key, start = self.name("key")
        key_span = self.span(start, start + len(key))
        self.skip(False)
        self.i += 1                                           # the `=`
        self.skip(False)
        self.value(table + (key,), key_span)

    def value(self, path: Path, key_span: Span | None) -> None:
        start, c = self.i, self.peek()
        if c in ("\"", "'"):
            if self.peek(3) == c * 3:
                raise self.refuse("a multi-line string")
            self.i += 1
            while self.text[self.i] != c:
                self.i += 2 if c == "\"" and self.text[self.i] == "\\" else 1
            self.i += 1
        elif c == "[":
            self.i += 1
            index = 0
            while True:
                self.skip(True)
                if self.peek() == "]":
                    break
                self.value(path + (index,), None)
                index += 1
                self.skip(True)
                if self.peek() == ",":
                    self.i += 1
            self.i += 1
        elif c == "{":
            self.i += 1
            while True:
                self.skip(False)
                if self.peek() == "}":
                    break
                self.pair(path)
                self.skip(False)
                if self.peek() == ",":
                    self.i += 1
            self.i += 1
        else:
            while self.i < len(self.text) and self.text[self.i] not in _SCALAR_END:
                self.i += 1
        value_span = self.span(start, self.i)
        self.spans[path] = (key_span or value_span, value_span)


def scan(text: str, path: str) -> dict[Path, tuple[Span, Span]]:
    """The spans of every table, key and value of ``text``, a document tomllib has
    accepted; raises ``Unsupported`` at a construct the scanner does not read."""
    return _Scanner(text, path).document()
