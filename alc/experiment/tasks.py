"""The task file: what an experiment's trials are drawn from (TOML).

``read(path)`` parses and checks it and returns a ``TaskConfig``, or raises
``TaskError`` with every problem as a located ``Diagnostic`` (R301-R304,
docs/experiment.md). Positions come from the world file's scanner
(alc.runtime.tomlspans), so the same subset of TOML is read.

    maps = ["paper", 100]            the domain file's own map, or N generated areas
    [tasks]      deliver | seat | fetch = weight
    [start]      robot = [areas]     where the robot may start (empty: any area)
    [objects]    areas = [areas]     where tables, dishes, people may stand
    [doors]      p_open = p          each door open at the start
    [deliver]    to = [areas]        where the dish is to go (empty: any other area)
    [fetch]      p_default = p       the dish is where the default says
    [exogenous]  lock = rate, move_person = rate      per door / person, per step
    [motion]     p_fail = p          (default: 1 - the calibration's p_success)
    [sensing]    p_seen_if_true = p, p_seen_if_false = p    (default: the calibration's)
    [agent]      threshold, looks, attempts, calibrated
    [limits]     max_steps, time_limit, wall
"""

from __future__ import annotations

import copy
import sys
from dataclasses import dataclass
from pathlib import Path

from alc.ast import Span
from alc.diagnostics import Diagnostic, Diagnostics, suggest
from alc.errors import AlcError
from alc.experiment.maps import ROOM
from alc.runtime.tomlspans import Unsupported, read_text, scan

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

KINDS = ("deliver", "seat", "fetch")
PROBABILITY, RATE, COUNT, SECONDS, FLAG, AREAS, WEIGHT = "probability", "rate", "count", "seconds", "flag", \
    "areas", "weight"
# table -> key -> (kind, default); None: from the calibration or unbounded
SCHEMA: dict[str, dict[str, tuple[str, object]]] = {
    "tasks": {kind: (WEIGHT, 1.0 if kind != "fetch" else 0.0) for kind in KINDS},
    "start": {"robot": (AREAS, [])},
    "objects": {"areas": (AREAS, [])},
    "doors": {"p_open": (PROBABILITY, 0.0)},
    "deliver": {"to": (AREAS, [])},
    "fetch": {"p_default": (PROBABILITY, 0.7)},
    "exogenous": {"lock": (RATE, 0.0), "move_person": (RATE, 0.0)},
    "motion": {"p_fail": (PROBABILITY, None)},
    "sensing": {"p_seen_if_true": (PROBABILITY, None), "p_seen_if_false": (PROBABILITY, None)},
    "agent": {"threshold": (PROBABILITY, None), "looks": (COUNT, 8), "attempts": (COUNT, 5),
              "calibrated": (FLAG, True)},
    "limits": {"max_steps": (COUNT, 40), "time_limit": (SECONDS, 0.0), "wall": (SECONDS, 300.0)},
}
TOP = {"maps"} | set(SCHEMA)


class TaskError(AlcError):
    """A task file with mistakes; ``diagnostics`` says where, ``sources`` maps
    the file's name to its text for ``alc.diagnostics.render_all``."""

    def __init__(self, message: str, diagnostics: list[Diagnostic] = (), sources: dict[str, str] | None = None):
        super().__init__(message)
        self.diagnostics = list(diagnostics)
        self.sources = dict(sources or {})


@dataclass(frozen=True)
class TaskConfig:
    """A checked task file: ``values[table][key]`` for every key of SCHEMA (the
    defaults filled in), the maps, and the file's text."""

    path: str
    text: str
    maps: tuple
    values: dict

    def get(self, dotted: str):
        table, key = dotted.split(".")
        return self.values[table][key]

    def with_values(self, changes: dict[str, object]) -> "TaskConfig":
        values = copy.deepcopy(self.values)
        maps = self.maps
        for dotted, value in changes.items():
            if dotted == "maps":
                maps = (value,)
            else:
                table, key = dotted.split(".")
                values[table][key] = value
        return TaskConfig(self.path, self.text, maps, values)

    def to_json(self) -> dict:
        return {"maps": list(self.maps), **self.values}


def resolve(key: str) -> str | None:
    """A sweep's key as ``table.key``: dotted as in the file, or bare for [agent]'s
    and [limits]' keys and ``maps``; None if the task file has no such key."""
    if key == "maps":
        return key
    if "." in key:
        table, name = key.split(".", 1)
        return key if name in SCHEMA.get(table, {}) else None
    for table in ("agent", "limits"):
        if key in SCHEMA[table]:
            return f"{table}.{key}"
    return None


def check_value(kind: str, value, areas: tuple[str, ...] | None = None) -> str | None:
    """Why ``value`` is not a ``kind``, or None."""
    number = isinstance(value, (int, float)) and not isinstance(value, bool)
    if kind == FLAG:
        return None if isinstance(value, bool) else "must be true or false"
    if kind == AREAS:
        if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
            return "must be an array of area names"
        unknown = [v for v in value if areas is not None and v not in areas]
        return f"names no area of the map: {', '.join(unknown)}" if unknown else None
    if not number:
        return "must be a number"
    if kind in (PROBABILITY, RATE) and not 0.0 <= value <= 1.0:
        return f"is {value}, not a probability in [0, 1]"
    if kind == COUNT and (not isinstance(value, int) or value < 1):
        return f"is {value}, not a whole number of at least 1"
    if kind in (SECONDS, WEIGHT) and value < 0:
        return f"is {value}: it cannot be negative"
    return None


def read(path: str | Path) -> TaskConfig:
    """Read and check a task file; raise ``TaskError``."""
    path = Path(path)
    text = read_text(path, "invalid-task-file", TaskError)
    return parse(text, str(path))


def parse(text: str, name: str) -> TaskConfig:
    """Check a task file's text (named ``name`` in diagnostics)."""
    found = Diagnostics()
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as error:
        line, column = getattr(error, "lineno", None) or 1, getattr(error, "colno", None) or 1
        found.report("invalid-task-file", Span(name, line, column, line, column + 1),
                     f"not valid TOML: {getattr(error, 'msg', None) or error}")
        raise TaskError(f"{name} is not valid TOML", found.items, {name: text}) from None
    try:
        spans = scan(text, name)
    except Unsupported as error:
        found.report("invalid-task-file", error.span, str(error).replace("world file", "task file"),
                     "write each table as [name] with bare keys, and strings on one line")
        raise TaskError(f"{name} uses TOML this reader does not support", found.items, {name: text}) from None

    def where(path: tuple, key: bool = False) -> Span:
        while path and path not in spans:
            path = path[:-1]
        if not path:
            return Span(name, 1, 1, 1, 2)
        return spans[path][0 if key else 1]

    for key in data:
        if key not in TOP:
            found.report("unknown-task-key", where((key,), True), f"unknown key `{key}` in the task file",
                         suggest(key, TOP) or f"the keys here are {', '.join(sorted(TOP))}")
    maps = data.get("maps", ["paper"])
    if not isinstance(maps, list) or not maps:
        found.report("task-wrong-type", where(("maps",)), "`maps` must be a non-empty array")
        maps = ["paper"]
    for i, spec in enumerate(maps):
        if spec != "paper" and (isinstance(spec, bool) or not isinstance(spec, int) or spec <= ROOM):
            found.report("task-value-out-of-range", where(("maps", i)),
                         f"`{spec}` is no map: \"paper\" (the domain file's own) or a number of areas above {ROOM} (a kitchen, which the laws name, needs a second room)")
    values: dict = {}
    for table, keys in SCHEMA.items():
        given = data.get(table, {})
        if not isinstance(given, dict):
            found.report("task-wrong-type", where((table,)), f"`{table}` must be a table")
            given = {}
        for key in given:
            if key not in keys:
                found.report("unknown-task-key", where((table, key), True), f"unknown key `{key}` in `[{table}]`",
                             suggest(key, keys) or f"the keys here are {', '.join(sorted(keys))}")
        values[table] = {}
        for key, (kind, default) in keys.items():
            value = given.get(key, default)
            problem = check_value(kind, value) if key in given else None
            if problem:
                code = "task-wrong-type" if problem.startswith("must") else "task-value-out-of-range"
                found.report(code, where((table, key)), f"`{table}.{key}` {problem}")
                value = default
            values[table][key] = float(value) if kind in (PROBABILITY, RATE, SECONDS, WEIGHT) \
                and value is not None else value
    if not found.items and sum(values["tasks"].values()) <= 0:
        found.report("task-value-out-of-range", where(("tasks",)), "every task kind has weight 0",
                     "give at least one of deliver, seat, fetch a positive weight")
    if found.items:
        raise TaskError(f"{name} has {len(found.items)} problem(s)", found.sorted(), {name: text})
    return TaskConfig(name, text, tuple(maps), values)


def check_map(config: TaskConfig, areas: tuple[str, ...], has_defaults: bool, map_name: str) -> list[Diagnostic]:
    """What the task file asks of a map that this one does not have: areas it
    names, and fetch tasks on a map without the domain's defaults."""
    found = Diagnostics()
    spans = scan(config.text, config.path) if config.text else {}

    def where(path):
        return spans[path][1] if path in spans else Span(config.path, 1, 1, 1, 2)

    for table, key in (("start", "robot"), ("objects", "areas"), ("deliver", "to")):
        problem = check_value(AREAS, config.values[table][key], areas)
        if problem:
            found.report("task-value-out-of-range", where((table, key)), f"`{table}.{key}` {problem} {map_name}")
    if config.values["tasks"]["fetch"] > 0 and not has_defaults:
        found.report("task-value-out-of-range", where(("tasks", "fetch")),
                     f"fetch tasks need the domain's defaults (where a dish of unknown place is), which the "
                     f"map {map_name} has not", "fetch on the paper's map only")
    return found.items
