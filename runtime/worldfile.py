"""The world file: a TOML description of a simulated world's truth and noise.

``read(path, signature)`` parses and checks it and returns a ``WorldConfig``, or
raises ``WorldError`` with every problem as a located ``Diagnostic`` (codes
R201-R209, docs/runtime.md "The simulated world"). Every key is checked against
the keys below and every atom against the manifest's signature: its name, its
arity, and the sort of each argument.

    seed = 7
    [initial]      true = [atoms], false = [atoms], statics = [atoms]
    [motion]       default | ACTION = { p_fail = p, p_slip = p }
    [sensing]      default | FLUENT | STATIC = { p_seen_if_true = p, p_seen_if_false = p, seconds = s }
    [durations]    default | look | ACTION = seconds
    [[exogenous]]  action = "lock(d2)", at = [steps] | rate = p
    [[scene]]      atoms = [atoms], when = [literals]
"""

from __future__ import annotations

import re
import sys
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType
from typing import Mapping

import clingo

from alc.ast import Span
from alc.diagnostics import Diagnostic, Diagnostics, suggest
from alc.errors import AlcError
from alc.runtime.manifest import Manifest
from alc.runtime.tomlspans import Unsupported, read_text, scan

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib


class WorldError(AlcError):
    """A world cannot be made: a world file with mistakes (``diagnostics`` says
    where), an initial state the domain refuses, or an atom or action the world
    does not know. ``sources`` maps a diagnostic's path to its text, for
    ``alc.diagnostics.render_all``."""

    def __init__(self, message: str, diagnostics: list[Diagnostic] = (), sources: dict[str, str] | None = None):
        super().__init__(message)
        self.diagnostics = list(diagnostics)
        self.sources = dict(sources or {})


@dataclass(frozen=True, slots=True)
class Motion:
    p_fail: float | None = None           # None: `default`'s, else 1 - the manifest's p_success
    p_slip: float | None = None           # None: `default`'s, else 0


@dataclass(frozen=True, slots=True)
class Sensing:
    p_seen_if_true: float | None = None   # None: the manifest's calibration
    p_seen_if_false: float | None = None
    seconds: float | None = None          # None: 0 per atom


@dataclass(frozen=True, slots=True)
class Exogenous:
    action: str
    at: tuple[int, ...] = ()
    rate: float | None = None


@dataclass(frozen=True, slots=True)
class Scene:
    atoms: tuple[str, ...]
    when: tuple[tuple[str, bool], ...] = ()    # (atom, must hold) pairs


@dataclass(frozen=True, slots=True)
class WorldConfig:
    """A checked world file. Atoms are canonical, as clingo prints them."""

    path: str | None = None
    seed: int | None = None
    initial: Mapping[str, bool] = field(default_factory=lambda: MappingProxyType({}))
    statics: tuple[str, ...] = ()
    motion: Mapping[str, Motion] = field(default_factory=lambda: MappingProxyType({}))
    sensing: Mapping[str, Sensing] = field(default_factory=lambda: MappingProxyType({}))
    durations: Mapping[str, float] = field(default_factory=lambda: MappingProxyType({}))
    exogenous: tuple[Exogenous, ...] = ()
    scene: tuple[Scene, ...] = ()
    spans: Mapping[tuple, Span] = field(default_factory=lambda: MappingProxyType({}))
    where: Mapping[str, Span] = field(default_factory=lambda: MappingProxyType({}))   # initial atom -> its string
    text: str = ""


@dataclass(frozen=True, slots=True)
class Signature:
    """The manifest's ``signature`` as the checks read it: each name's kind and
    argument sorts, and the members of every sort (its subsorts' objects and its
    integer range), computed once."""

    fluents: Mapping[str, tuple[str, tuple[str, ...]]]      # name -> (basic|defined, args)
    statics: Mapping[str, tuple[str, ...]]
    actions: Mapping[str, tuple[str, tuple[str, ...]]]      # name -> (agent|exogenous, args)
    members: Mapping[str, frozenset[str]]                   # sort -> members; "" -> every object

    @classmethod
    def from_manifest(cls, manifest: Manifest) -> "Signature":
        sig = manifest.signature
        return cls(
            fluents=MappingProxyType({p.name: (p.kind, p.args) for p in sig.fluents.values()}),
            statics=MappingProxyType({p.name: p.args for p in sig.statics.values()}),
            actions=MappingProxyType({p.name: (p.kind, p.args) for p in sig.actions.values()}),
            members=MappingProxyType({"": frozenset().union(*(sig.members(n) for n in sig.sorts)),
                                      **{name: sig.members(name) for name in sig.sorts}}))

    @property
    def every(self) -> frozenset[str]:
        """Every object (and integer) of the domain."""
        return self.members.get("", frozenset())

    def kind(self, name: str) -> str | None:
        """basic, defined, static, agent or exogenous; None for an undeclared name."""
        if name in self.fluents:
            return self.fluents[name][0]
        if name in self.statics:
            return "static"
        return self.actions[name][0] if name in self.actions else None

    def args(self, name: str) -> tuple[str, ...] | None:
        if name in self.fluents:
            return self.fluents[name][1]
        if name in self.statics:
            return self.statics[name]
        if name in self.actions:
            return self.actions[name][1]
        return None


TOP = {"seed", "initial", "motion", "sensing", "durations", "exogenous", "scene"}
INITIAL = {"true", "false", "statics"}
MOTION = {"p_fail", "p_slip"}
SENSING = {"p_seen_if_true", "p_seen_if_false", "seconds"}
EXOGENOUS = {"action", "at", "rate"}
SCENE = {"atoms", "when"}
_AT = re.compile(r"\(at line (\d+), column (\d+)\)")


class _Checker:
    def __init__(self, text: str, path: str, signature: Signature):
        self.text, self.path, self.sig = text, path, signature
        self.found = Diagnostics()
        self.spans: dict = {}

    def where(self, path: tuple, key: bool = False) -> Span:
        while path and path not in self.spans:
            path = path[:-1]
        if not path:
            return Span(self.path, 1, 1, 1, 2)
        key_span, value_span = self.spans[path]
        return key_span if key else value_span

    def report(self, name: str, path: tuple, message: str, help: str | None = None, key: bool = False):
        self.found.report(name, self.where(path, key), message, help)

    def table(self, path: tuple, value, allowed: set[str], names: str | None = None) -> dict:
        """A table's value, each key checked; ``names`` says what the keys other
        than `default` and `look` name (an agent action, a fluent or static),
        so that a misspelt name is R203, not an unknown key."""
        if not isinstance(value, dict):
            self.report("world-wrong-type", path, f"`{_dotted(path)}` must be a table")
            return {}
        for key in value:
            if key in allowed:
                continue
            if names is not None:
                self.report("unknown-world-name", path + (key,), f"`{key}` in `[{_dotted(path)}]` is not {names}",
                            suggest(key, allowed), key=True)
            else:
                self.report("unknown-world-key", path + (key,), f"unknown key `{key}` in `{_dotted(path) or 'the file'}`",
                            suggest(key, allowed) or f"the keys here are {', '.join(sorted(allowed))}", key=True)
        return value

    def number(self, path: tuple, value, probability: bool) -> float | None:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            self.report("world-wrong-type", path, f"`{_dotted(path)}` must be a number")
            return None
        if probability and not 0.0 <= value <= 1.0:
            self.report("world-probability-out-of-range", path, f"`{_dotted(path)}` is {value}, not a probability in [0, 1]")
            return None
        if not probability and value < 0:
            self.report("negative-time", path, f"`{_dotted(path)}` is {value}: a time cannot be negative")
            return None
        return float(value)

    def strings(self, path: tuple, value) -> list[tuple[tuple, str]]:
        if not isinstance(value, list):
            self.report("world-wrong-type", path, f"`{_dotted(path)}` must be an array of strings")
            return []
        out = []
        for i, item in enumerate(value):
            if isinstance(item, str):
                out.append((path + (i,), item))
            else:
                self.report("world-wrong-type", path + (i,), f"`{_dotted(path)}` must hold strings, not {item!r}")
        return out

    def atom(self, path: tuple, text: str, kinds: tuple[str, ...], negatable: bool = False) -> tuple[str, bool] | None:
        """A ground atom of one of ``kinds`` (basic, defined, static, agent,
        exogenous), checked against the signature: (canonical text, positive)."""
        positive = True
        body = text.strip()
        if negatable and body.startswith("-"):
            positive, body = False, body[1:]
        try:
            symbol = clingo.parse_term(body)
        except RuntimeError:
            symbol = None
        if symbol is None or symbol.type != clingo.SymbolType.Function or symbol.negative or not symbol.name:
            self.report("invalid-world-file", path, f"`{text}` is not a ground atom such as `has_location(rob1,a2)`")
            return None
        name = symbol.name
        kind = self.sig.kind(name)
        if kind not in kinds:
            wanted = " or ".join(_KIND_WORDS[k] for k in kinds)
            names = [n for n in (*self.sig.fluents, *self.sig.statics, *self.sig.actions) if self.sig.kind(n) in kinds]
            what = f"is {_KIND_WORDS[kind]}, not " if kind else "is not declared as "
            self.report("unknown-world-name", path, f"`{name}` {what}{wanted}", suggest(name, names))
            return None
        sorts = self.sig.args(name)
        if len(symbol.arguments) != len(sorts):
            self.report("world-wrong-arity", path,
                        f"`{name}` takes {len(sorts)} argument(s) ({', '.join(sorts)}), not {len(symbol.arguments)}")
            return None
        for argument, sort in zip(symbol.arguments, sorts):
            constant = str(argument)
            if constant not in self.sig.every:
                self.report("unknown-world-object", path, f"`{constant}` is not an object of the domain",
                            suggest(constant, self.sig.every))
                return None
            if constant not in self.sig.members.get(sort, ()):
                self.report("world-wrong-sort", path, f"`{constant}` is not of sort `{sort}` in `{text}`")
                return None
        return str(symbol), positive


_KIND_WORDS = {"basic": "a basic fluent", "defined": "a defined fluent", "static": "a static",
               "agent": "an agent action", "exogenous": "an exogenous action", None: "undeclared"}
FLUENTS = ("basic", "defined", "static")


def _dotted(path: tuple) -> str:
    return ".".join(str(p) if isinstance(p, str) else f"[{p}]" for p in path).replace(".[", "[")


def read(path: str | Path, signature: Signature) -> WorldConfig:
    """Read and check a world file against a signature; raise ``WorldError``."""
    path = Path(path)
    text = read_text(path, "invalid-world-file", WorldError)
    return parse(text, path.name, signature)


def parse(text: str, name: str, signature: Signature) -> WorldConfig:
    """Check a world file's text (named ``name`` in diagnostics)."""
    checker = _Checker(text, name, signature)
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as error:
        line, column = getattr(error, "lineno", None), getattr(error, "colno", None)
        match = _AT.search(str(error))
        if line is None and match:
            line, column = int(match.group(1)), int(match.group(2))
        elif line is None and "end of document" in str(error):
            lines = text.rstrip().splitlines() or [""]
            line, column = len(lines), len(lines[-1]) + 1      # just after the last text
        message = _AT.sub("", getattr(error, "msg", None) or str(error)).replace("(at end of document)", "").strip()
        checker.found.report("invalid-world-file", Span(name, line or 1, column or 1, line or 1, (column or 1) + 1),
                             f"not valid TOML: {message}")
        raise WorldError(f"{name} is not valid TOML", checker.found.items, {name: text}) from None
    try:
        checker.spans = scan(text, name)
    except Unsupported as error:
        checker.found.report("invalid-world-file", error.span, str(error),
                             "write each table as [name] with bare keys, and strings on one line")
        raise WorldError(f"{name} uses TOML this reader does not support", checker.found.items, {name: text}) from None
    config = _check(checker, data)
    if checker.found.has_errors:
        raise WorldError(f"{name} has {len(checker.found)} problem(s)", checker.found.sorted(), {name: text})
    return config


def _check(c: _Checker, data: dict) -> WorldConfig:
    c.table((), data, TOP)
    seed = data.get("seed")
    if seed is not None and (isinstance(seed, bool) or not isinstance(seed, int) or seed < 0):
        c.report("world-wrong-type", ("seed",), "`seed` must be a non-negative integer")
        seed = None
    initial: dict[str, bool] = {}
    where: dict[str, Span] = {}
    statics: list[str] = []
    table = c.table(("initial",), data.get("initial", {}), INITIAL)
    for key, value in (("true", True), ("false", False)):
        for path, text in c.strings(("initial", key), table.get(key, [])):
            atom = c.atom(path, text, ("basic",))
            if atom:
                initial[atom[0]] = value
                where[atom[0]] = c.where(path)
    for path, text in c.strings(("initial", "statics"), table.get("statics", [])):
        atom = c.atom(path, text, ("static",))
        if atom:
            statics.append(atom[0])

    agent = {n for n, (k, _) in c.sig.actions.items() if k == "agent"}
    motion = {}
    for name, entry in c.table(("motion",), data.get("motion", {}), agent | {"default"},
                                   "an agent action of the domain (or `default`)").items():
        if name != "default" and name not in agent:
            continue
        entry = c.table(("motion", name), entry, MOTION)
        values = {k: c.number(("motion", name, k), v, True) for k, v in entry.items() if k in MOTION}
        if (values.get("p_fail") or 0.0) + (values.get("p_slip") or 0.0) > 1.0:
            c.report("world-probability-out-of-range", ("motion", name),
                     f"`motion.{name}`: p_fail + p_slip is above 1")
        if values.get("p_slip") and "connected" not in c.sig.statics:
            c.report("invalid-world-file", ("motion", name, "p_slip"),
                     "`p_slip` needs a static `connected(location, location)` in the domain")
        motion[name] = Motion(values.get("p_fail"), values.get("p_slip"))

    observable = set(c.sig.fluents) | set(c.sig.statics)
    sensing = {}
    for name, entry in c.table(("sensing",), data.get("sensing", {}), observable | {"default"},
                                   "a fluent or static of the domain (or `default`)").items():
        if name != "default" and name not in observable:
            continue
        entry = c.table(("sensing", name), entry, SENSING)
        values = {k: c.number(("sensing", name, k), v, k != "seconds") for k, v in entry.items() if k in SENSING}
        sensing[name] = Sensing(values.get("p_seen_if_true"), values.get("p_seen_if_false"), values.get("seconds"))

    durations = {}
    timed = agent | {"default", "look"}
    for name, value in c.table(("durations",), data.get("durations", {}), timed,
                                   "an agent action of the domain (or `default`, `look`)").items():
        if name in timed:
            seconds = c.number(("durations", name), value, False)
            if seconds is not None:
                durations[name] = seconds

    exogenous = []
    for i, entry in enumerate(_tables(c, "exogenous", data)):
        entry = c.table(("exogenous", i), entry, EXOGENOUS)
        if "action" not in entry:
            c.report("invalid-world-file", ("exogenous", i), "an [[exogenous]] table needs `action`")
            continue
        action = None
        if isinstance(entry["action"], str):
            action = c.atom(("exogenous", i, "action"), entry["action"], ("exogenous",))
        else:
            c.report("world-wrong-type", ("exogenous", i, "action"), "`action` must be a string")
        if ("at" in entry) == ("rate" in entry):
            c.report("invalid-world-file", ("exogenous", i), "an [[exogenous]] table needs either `at` or `rate`")
            continue
        at: list[int] = []
        if "at" in entry:
            steps = entry["at"] if isinstance(entry["at"], list) else [entry["at"]]
            for j, step in enumerate(steps):
                at_path = ("exogenous", i, "at", j) if isinstance(entry["at"], list) else ("exogenous", i, "at")
                if isinstance(step, bool) or not isinstance(step, int):
                    c.report("world-wrong-type", at_path, "`at` must list step numbers (integers)")
                elif step < 0:
                    c.report("negative-time", at_path, f"step {step} is negative")
                else:
                    at.append(step)
        rate = c.number(("exogenous", i, "rate"), entry["rate"], True) if "rate" in entry else None
        if action:
            exogenous.append(Exogenous(action[0], tuple(sorted(set(at))), rate))

    scene = []
    for i, entry in enumerate(_tables(c, "scene", data)):
        entry = c.table(("scene", i), entry, SCENE)
        atoms = [a for p, t in c.strings(("scene", i, "atoms"), entry.get("atoms", []))
                 if (a := c.atom(p, t, FLUENTS))]
        when = [a for p, t in c.strings(("scene", i, "when"), entry.get("when", []))
                if (a := c.atom(p, t, FLUENTS, negatable=True))]
        scene.append(Scene(tuple(a for a, _ in atoms), tuple(when)))

    spans = {path: value for path, (_, value) in c.spans.items()}
    return WorldConfig(path=c.path, seed=seed, initial=MappingProxyType(initial), statics=tuple(statics),
                       motion=MappingProxyType(motion), sensing=MappingProxyType(sensing),
                       durations=MappingProxyType(durations), exogenous=tuple(exogenous), scene=tuple(scene),
                       spans=MappingProxyType(spans), where=MappingProxyType(where), text=c.text)


def _tables(c: _Checker, key: str, data: dict) -> list:
    value = data.get(key, [])
    if not isinstance(value, list) or not all(isinstance(v, dict) for v in value):
        c.report("world-wrong-type", (key,), f"`{key}` must be an array of tables: write [[{key}]]")
        return []
    return value
