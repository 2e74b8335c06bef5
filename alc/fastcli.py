"""Reading a plain `alc COMMAND ...` command line without typer's coercion.

typer 0.29 coerces every value but a flag's through a pydantic ``TypeAdapter``:
importing pydantic and building the adapters of one command cost about 400M
instructions, a quarter of `alc plan` on Example 1 (bench/bench_startup.py), and
as much before every other command. In the process that `alc` runs
(``alc.cli.main``), a command line made only of what this module reads exactly as
typer does goes straight to its command; anything else (a help option, a mistake,
`--option=value`, an option given twice, `--`, an option's value that starts with
`-`, a declaration this module does not know) goes to typer, which reads it, or
says what is wrong with it, as ever.

What is read comes from typer's own declarations, the commands' parameters in
alc/cli.py (their ``typer.Option`` and ``typer.Argument``), so a new option needs
nothing here. tests/test_startup.py checks, on many command lines, that where this
module reads one, typer reads the same values from it.
"""

from __future__ import annotations

import enum
import inspect
import os
import re
import stat
import typing
from pathlib import Path

_INTEGER = re.compile(r"(?:0|[1-9][0-9]{0,8})\Z")
_DECIMAL = re.compile(r"(?:0|[1-9][0-9]{0,8})(?:\.[0-9]{1,9})?\Z")

# Declarations that change how typer reads a value: each must be as typer's
# default has it, or the command line goes to typer.
_PLAIN = {"callback": None, "expose_value": True, "is_eager": False, "envvar": None,
          "default_factory": None, "parser": None, "case_sensitive": True, "clamp": False, "formats": None,
          "mode": None, "encoding": None, "lazy": None, "atomic": False, "writable": False,
          "resolve_path": False, "allow_dash": False, "path_type": None, "prompt": False,
          "confirmation_prompt": False, "hide_input": False, "count": False, "is_flag": None,
          "flag_value": None}


class _Defer(Exception):
    """This command line goes to typer."""


def run(app, arguments: list[str]) -> bool:
    """Run the command ``arguments`` name, if this module reads them; False where
    typer is to. The command ends as in typer's standalone mode: its
    ``typer.Exit`` with ``SystemExit`` and that code, end of input with
    "Aborted!" and 1, a reader of its output that went away with 1."""
    import errno
    import sys

    import typer

    parsed = parse(app, arguments)
    if parsed is None:
        return False
    command, values = parsed
    try:
        command(**values)
    except typer.Exit as done:
        raise SystemExit(done.exit_code) from None
    except EOFError:
        print(file=sys.stderr)
        print("Aborted!", file=sys.stderr)
        raise SystemExit(1) from None
    except OSError as error:
        if error.errno != errno.EPIPE:
            raise
        raise SystemExit(1) from None
    return True


def parse(app, arguments: list[str]):
    """The command and its keyword arguments as typer would pass them, or None."""
    try:
        return _parse(app, arguments)
    except _Defer:
        return None


def _parse(app, arguments: list[str]):
    import typer.core
    import typer.models

    if not arguments or app.registered_callback is not None or app.registered_groups \
            or not isinstance(app.info.callback, (type(None), typer.models.DefaultPlaceholder)):
        raise _Defer
    name, rest = arguments[0], arguments[1:]
    found = [c for c in app.registered_commands if c.name == name]
    if len(found) != 1:
        raise _Defer
    info = found[0]
    if info.cls not in (None, typer.core.TyperCommand) or info.context_settings is not None or info.deprecated \
            or not info.add_help_option or info.no_args_is_help:
        raise _Defer
    command = info.callback
    hints = typing.get_type_hints(command)
    options: dict[str, tuple[str, type, object]] = {}
    positional: list[tuple[str, type, object]] = []
    values: dict[str, object] = {}
    listed = None   # the one argument that takes every word after the others (lint's paths)
    for parameter in inspect.signature(command).parameters.values():
        declared = parameter.default
        annotation = hints.get(parameter.name)
        if typing.get_origin(annotation) is list and isinstance(declared, typer.models.ArgumentInfo) \
                and listed is None and declared.default is ...:
            (annotation,) = typing.get_args(annotation)
            listed = parameter.name
        elif listed is not None and isinstance(declared, typer.models.ArgumentInfo):
            raise _Defer   # an argument after the list one
        kind, _ = _kind(annotation)
        if not isinstance(declared, typer.models.ParameterInfo):
            raise _Defer
        for key, plain in _PLAIN.items():
            if getattr(declared, key, plain) != plain:
                raise _Defer
        if isinstance(declared, typer.models.OptionInfo):
            decls = list(declared.param_decls or ())
            if not decls or any(not d.startswith("-") or "/" in d or d in options for d in decls):
                raise _Defer
            if kind is bool and declared.default is not False:
                raise _Defer
            for decl in decls:
                options[decl] = (parameter.name, kind, declared)
            values[parameter.name] = declared.default
        elif isinstance(declared, typer.models.ArgumentInfo):
            if declared.param_decls or (declared.default is not ... and declared.default is not None) \
                    or kind is bool:
                raise _Defer
            positional.append((parameter.name, kind, declared))
            values[parameter.name] = None
        else:
            raise _Defer
    if all(kind is bool for _, kind, _ in [*options.values(), *positional]):
        raise _Defer   # typer coerces no value here: it costs no more than this module
    given: set[str] = set()
    words: list[str] = []
    tokens = iter(rest)
    for token in tokens:
        if token.startswith("-"):
            if token not in options:   # --help, --name=value, -abc, --, -, a negative number
                raise _Defer
            name, kind, declared = options[token]
            if name in given:
                raise _Defer
            given.add(name)
            if kind is bool:
                values[name] = True
                continue
            value = next(tokens, None)
            if value is None or value.startswith("-"):
                raise _Defer
            values[name] = _value(value, kind, declared)
        else:
            words.append(token)
    if listed is not None:
        *single, (name, kind, declared) = positional
        if len(words) <= len(single):
            raise _Defer
        values[name] = [_value(word, kind, declared) for word in words[len(single):]]
        words, positional = words[:len(single)], single
    if len(words) > len(positional):
        raise _Defer
    for (name, kind, declared), word in zip(positional, words):
        values[name] = _value(word, kind, declared)
    for name, kind, declared in positional[len(words):]:
        if declared.default is ...:
            raise _Defer
    return command, values


def _kind(annotation):
    """The one type of a parameter, and whether it may be None."""
    optional = False
    if typing.get_origin(annotation) is typing.Union:
        members = [a for a in typing.get_args(annotation) if a is not type(None)]
        if len(members) != 1:
            raise _Defer
        annotation, optional = members[0], True
    if annotation in (bool, int, float, str, Path) or \
            (isinstance(annotation, type) and issubclass(annotation, enum.Enum)):
        return annotation, optional
    raise _Defer


def _value(text: str, kind, declared):
    if kind is str:
        return text
    if kind is int or kind is float:
        if not (_INTEGER if kind is int else _DECIMAL).match(text):
            raise _Defer
        number = kind(text)
        if (declared.min is not None and number < declared.min) or \
                (declared.max is not None and number > declared.max):
            raise _Defer
        return number
    if kind is Path:
        return _path(text, declared)
    members = [m for m in kind if m.value == text]
    if len(members) != 1:
        raise _Defer
    return members[0]


def _path(text: str, declared) -> Path:
    """The path, where it passes typer's checks (else typer says why not)."""
    if not text:
        raise _Defer
    try:
        mode = os.stat(text).st_mode
    except (OSError, ValueError):
        if declared.exists:
            raise _Defer from None
        return Path(text)
    if (not declared.file_okay and stat.S_ISREG(mode)) or (not declared.dir_okay and stat.S_ISDIR(mode)) \
            or (declared.readable and not os.access(text, os.R_OK)):
        raise _Defer
    return Path(text)
