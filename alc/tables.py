"""Lark's analysis of the AL grammar kept between processes, as JSON.

Building the LALR tables and the contextual lexers takes several times longer
than loading them, and every command builds the parser. Lark's own cache is a
pickle, and Lark unpickles the start of the file before it compares the hash
that says whether the file is its own: a file planted in the cache folder ran
its payload. This file is JSON, which loading cannot make run anything: Lark's
``memo_serialize`` gives plain data (dicts, lists, tuples, strings, numbers),
and JSON keeps it all with two tags, for tuples and for dicts whose keys are not
strings.

A file is loaded only where it and its folder belong to the user who runs alc
and no one else may write them, so that the tables that decide what a name is
cannot come from anyone else; and only with the key of the grammar, its options
and Lark's version. Anything else (no such file, another key, a file that does
not load) is rebuilt and written anew, atomically.
"""

from __future__ import annotations

import json
import os
import stat
import tempfile
from typing import Any

from lark import Lark

from alc import lark_internals

FORMAT = "alc-lark-tables 1"
_TUPLE, _PAIRS = "\x00tuple", "\x00pairs"


def load(path: str, key: str, transformer: Any) -> Lark | None:
    """The parser from the tables kept at ``path``, with ``transformer``'s
    callbacks, or None where there is no file with this key that may be trusted."""
    try:
        flags = os.O_RDONLY | getattr(os, "O_NOFOLLOW", 0)
        descriptor = os.open(path, flags)
    except OSError:
        return None
    try:
        with os.fdopen(descriptor, "rb") as file:
            if not (_trusted(os.fstat(file.fileno())) and _trusted(os.stat(os.path.dirname(path)))):
                return None
            kept = json.loads(file.read(), object_hook=_decode)
        if kept.get("key") != key:
            return None
        return lark_internals.load_tables(kept["data"], kept["memo"], transformer)
    except Exception:  # a damaged or foreign file, or a Lark that loads differently: rebuild
        return None


def save(lark: Lark, path: str, key: str) -> None:
    """Keep ``lark``'s tables at ``path`` (readable and writable by the user
    only), replacing the file at once; nothing where that fails."""
    try:
        # The options given again at every load (the transformer) are not data.
        data, memo = lark_internals.tables(lark)
        text = json.dumps({"key": key, "data": _encode(data), "memo": _encode(memo)},
                          separators=(",", ":"))
    except (ImportError, AttributeError, TypeError, ValueError):
        return
    folder = os.path.dirname(path)
    try:
        descriptor, temporary = tempfile.mkstemp(dir=folder, prefix=".parser-", suffix=".json")
    except OSError:
        return
    try:
        with os.fdopen(descriptor, "w", encoding="utf-8") as file:
            file.write(text)
        os.replace(temporary, path)
    except OSError:
        try:
            os.unlink(temporary)
        except OSError:
            pass


def _trusted(status: os.stat_result) -> bool:
    """Whether a file or folder belongs to this user and no one else may write it.
    Where there are no user ids (Windows), nothing is trusted: the parser is built."""
    getuid = getattr(os, "getuid", None)
    return getuid is not None and status.st_uid == getuid() and \
        not status.st_mode & (stat.S_IWGRP | stat.S_IWOTH)


def _encode(value: Any) -> Any:
    if isinstance(value, dict):
        if all(type(name) is str for name in value):
            return {name: _encode(item) for name, item in value.items()}
        return {_PAIRS: [[_encode(name), _encode(item)] for name, item in value.items()]}
    if isinstance(value, tuple):
        return {_TUPLE: [_encode(item) for item in value]}
    if isinstance(value, list):
        return [_encode(item) for item in value]
    if value is None or type(value) in (str, int, float, bool):
        return value
    raise TypeError(f"Lark's tables hold a {type(value).__name__}, which JSON cannot keep")


def _decode(value: dict[str, Any]) -> Any:
    if len(value) == 1:
        if _TUPLE in value:
            return tuple(value[_TUPLE])
        if _PAIRS in value:
            return {name: item for name, item in value[_PAIRS]}
    return value
