"""Reading the data files alc is given (a calibration in JSON or TOML, a
pyproject.toml) without Python's limits showing as internal errors.

Python's json and tomllib parse nested arrays and tables by recursion, and refuse
integers of more than 4,300 digits with a bare ValueError: a file nested 2,000
deep or holding a 5,000-digit number ended `alc` with "internal error".
``decode`` parses a text and returns either the data or the problem with its
line and column; nesting deeper than MAX_NESTING is refused before parsing.
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass
from types import ModuleType
from typing import Any

from alc.ast import position

MAX_NESTING = 64
_DIGITS = re.compile(r"\d{4301,}")
_AT = re.compile(r"\(at line (\d+), column (\d+)\)")


@dataclass(frozen=True)
class Problem:
    message: str
    line: int = 1
    column: int = 1


def decode(text: str, toml: bool) -> tuple[Any, Problem | None]:
    """``(data, None)``, or ``(None, Problem)`` where the text cannot be read as
    JSON (or TOML, with ``toml``)."""
    deep = too_deep(text, toml)
    if deep is not None:
        return None, deep
    try:
        if toml:
            tomllib = toml_module()
            try:
                return tomllib.loads(text), None
            except tomllib.TOMLDecodeError as error:
                found = _AT.search(str(error))
                line, column = (int(found[1]), int(found[2])) if found else (1, 1)
                return None, Problem(f"not valid TOML: {_AT.sub('', str(error)).strip()}", line, column)
        try:
            return json.loads(text), None
        except json.JSONDecodeError as error:
            return None, Problem(f"not valid JSON: {error.msg}", error.lineno, error.colno)
    except RecursionError:
        return None, Problem(f"nested too deeply to read (at most {MAX_NESTING} levels)")
    except ValueError:
        # Python's limit on the digits of an integer (the decode errors are
        # ValueErrors too, and are caught above).
        found = _DIGITS.search(text)
        line, column = position(text, found.start()) if found else (1, 1)
        return None, Problem("a number of more than 4,300 digits", line, column)


def toml_module() -> ModuleType:
    """Python 3.11's tomllib, or the tomli package on 3.10 (ImportError without)."""
    try:
        import tomllib
    except ImportError:
        import tomli as tomllib  # type: ignore[import-not-found, no-redef]
    return tomllib


def too_deep(text: str, toml: bool) -> Problem | None:
    """Where arrays and tables (objects) nest more than MAX_NESTING deep, outside
    strings (and TOML's comments), if they do."""
    depth, index, size = 0, 0, len(text)
    quotes = ('"', "'") if toml else ('"',)
    while index < size:
        char = text[index]
        if char in quotes:
            triple = toml and text.startswith(char * 3, index)
            end = _string_end(text, index, char, triple)
            index = end
            continue
        if toml and char == "#":
            newline = text.find("\n", index)
            index = size if newline < 0 else newline
            continue
        if char in "[{":
            depth += 1
            if depth > MAX_NESTING:
                line, column = position(text, index)
                return Problem(f"arrays and tables nested more than {MAX_NESTING} deep", line, column)
        elif char in "]}":
            depth = max(0, depth - 1)
        index += 1
    return None


def _string_end(text: str, start: int, quote: str, triple: bool) -> int:
    """The index just past the string that opens at ``start``."""
    if triple:
        end = text.find(quote * 3, start + 3)
        return len(text) if end < 0 else end + 3
    index = start + 1
    while index < len(text):
        char = text[index]
        if char == "\\" and quote == '"':
            index += 2
            continue
        if char == quote or char == "\n":
            return index + 1
        index += 1
    return index
