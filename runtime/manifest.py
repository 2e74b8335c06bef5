"""Reading a compiled artifact: the manifest JSON and the ASP program beside it.

The runtime reads only what ``alc compile`` wrote; it never imports the compiler.
A manifest of another major format version is refused with a message that says
which versions this runtime reads.
"""

from __future__ import annotations

import hashlib
import json
import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType
from typing import Mapping

from alc.errors import AlcError

FORMAT = "alc-manifest"
SUPPORTED_MAJOR = 1
SCHEMAS_SINCE_MINOR = 1
CATEGORICAL, BERNOULLI = "categorical", "bernoulli"


class ManifestError(AlcError):
    """The manifest cannot be used by this runtime; the message says why."""


@dataclass(frozen=True, slots=True)
class Family:
    """A lifted random variable: a categorical one per ground key ``fluent(x..)``
    over the relevant members of ``values`` plus none, or a Bernoulli per atom."""

    fluent: str
    kind: str
    args: tuple[str, ...]
    key: tuple[str, ...]
    values: str | None
    p_observed_if_true: float
    p_observed_if_false: float
    prior_confidence: float


@dataclass(frozen=True, slots=True)
class Schema:
    """The belief schema of one action."""

    action: str
    kind: str
    args: tuple[str, ...]
    relevant: tuple[str, ...]
    families: tuple[Family, ...]
    derived: tuple[str, ...]
    p_success: float

    def sorts(self) -> frozenset[str]:
        """Every sort a family's key or values names."""
        return frozenset(s for f in self.families for s in (*f.key, *([f.values] if f.values else ())))


@dataclass(frozen=True, slots=True)
class Relevance:
    """The names of the ASP part and atoms that hold ground relevance."""

    part: str
    changed: str
    object: str
    fluent: str


@dataclass(frozen=True, slots=True)
class Predicate:
    """A declared fluent, static or action: name, kind and argument sorts."""

    name: str
    kind: str
    args: tuple[str, ...]


@dataclass(frozen=True, slots=True)
class Sort:
    name: str
    parents: tuple[str, ...]
    objects: tuple[str, ...]
    range: tuple[int, int] | None


@dataclass(frozen=True, slots=True)
class Signature:
    """The domain's names, as the manifest lists them."""

    sorts: Mapping[str, Sort]
    fluents: Mapping[str, Predicate]
    statics: Mapping[str, Predicate]
    actions: Mapping[str, Predicate]

    def members(self, sort: str) -> frozenset[str]:
        """The objects (or integers, as text) of a sort and of every sort below it."""
        found: set[str] = set()
        for entry in self.sorts.values():
            if entry.name == sort or sort in self._ancestors(entry.name):
                found.update(entry.objects)
                if entry.range is not None:
                    found.update(str(i) for i in range(entry.range[0], entry.range[1] + 1))
        return frozenset(found)

    def _ancestors(self, name: str) -> set[str]:
        seen, todo = set(), [name]
        while todo:
            for parent in self.sorts[todo.pop()].parents:
                if parent not in seen and parent in self.sorts:
                    seen.add(parent)
                    todo.append(parent)
        return seen


@dataclass(frozen=True, slots=True)
class Rule:
    """A CR rule or default: how an applied instance ``name(x..)`` reads in an
    explanation (``explains`` in terms of ``variables``)."""

    name: str
    kind: str
    variables: tuple[str, ...]
    explains: str


@dataclass(frozen=True, slots=True)
class Manifest:
    """A loaded manifest: where its programs are, and its belief schemas. The
    programs are read on demand and checked against the sha256 the manifest
    records: a program changed after it was compiled is refused."""

    path: Path
    name: str
    version: str
    program: Path
    program_sha256: str
    scenario_program: Path | None
    scenario_sha256: str | None
    current_step: int
    parts: tuple[str, ...]
    relevance: Relevance
    commit_threshold: float
    schemas: Mapping[str, Schema]
    signature: Signature
    sensing: Mapping[str, tuple[float, float]] = field(default_factory=lambda: MappingProxyType({"": (0.9, 0.1)}))
    restoring: bool | None = None          # None: a manifest before 1.4 does not say
    rules: tuple[Rule, ...] = ()
    _texts: dict = field(default_factory=dict, compare=False, repr=False)

    def program_text(self) -> str:
        return self._read(self.program, self.program_sha256)

    def scenario_text(self) -> str | None:
        if self.scenario_program is None:
            return None
        return self._read(self.scenario_program, self.scenario_sha256)

    def programs(self) -> list[str]:
        """The domain's program, and the scenario's if it was compiled with one."""
        scenario = self.scenario_text()
        return [self.program_text()] + ([scenario] if scenario is not None else [])

    def _read(self, path: Path, sha256: str | None) -> str:
        text = self._texts.get(path)
        if text is not None:
            return text
        try:
            data = path.read_bytes()
        except OSError as error:
            raise ManifestError(f"{self.path.name}: cannot read the program {path.name}: "
                                f"{error.strerror or error}") from None
        if hashlib.sha256(data).hexdigest() != sha256:
            raise ManifestError(f"{self.path.name}: the program {path.name} is not the one it was compiled "
                                f"with (its sha256 differs from the manifest's): compile the domain again")
        try:
            text = data.decode("utf-8")
        except UnicodeDecodeError:
            raise ManifestError(f"{self.path.name}: the program {path.name} is not UTF-8 text") from None
        if "\0" in text:
            raise ManifestError(f"{self.path.name}: the program {path.name} holds a NUL byte")
        self._texts[path] = text
        return text

    def schema(self, action: str) -> Schema:
        """The schema of an action, by name or by a ground action such as ``move(rob1,a2)``."""
        name = action.split("(", 1)[0].strip()
        if name not in self.schemas:
            known = ", ".join(sorted(self.schemas))
            raise ManifestError(f"{self.path.name} has no belief schema for `{name}` (it has {known})")
        return self.schemas[name]

    def observation(self, fluent: str) -> tuple[float, float]:
        """The calibration's p(observed | true) and p(observed | false) of a fluent
        (its own, or the defaults)."""
        return self.sensing.get(fluent, self.sensing[""])

    def agent_actions(self) -> dict[str, int]:
        """Each agent action's name and number of arguments."""
        return {p.name: len(p.args) for p in self.signature.actions.values() if p.kind == "agent"}

    @property
    def has_exogenous(self) -> bool:
        return any(p.kind == "exogenous" for p in self.signature.actions.values())


MAX_BYTES = 256 * 1024 * 1024   # a manifest is read whole: refuse one larger than this


def load(path: str | Path) -> Manifest:
    """Read and check a manifest file written by ``alc compile``: every key the
    runtime reads, with its type and range; the programs' paths (file names in the
    manifest's folder); their sha256 when they are read."""
    path = Path(path)
    try:
        if path.stat().st_size > MAX_BYTES:
            raise ManifestError(f"{path} is larger than a manifest can be ({MAX_BYTES} bytes)")
        data = json.loads(path.read_bytes().decode("utf-8"))
    except OSError as error:
        raise ManifestError(f"cannot read {path}: {error.strerror or error}") from None
    except UnicodeDecodeError:
        raise ManifestError(f"{path} is not UTF-8 text") from None
    except json.JSONDecodeError as error:
        raise ManifestError(f"{path} is not JSON: {error.msg} at line {error.lineno}") from None
    except RecursionError:
        raise ManifestError(f"{path} is nested too deeply to be a manifest") from None
    return parse(data, path)


def parse(data: dict, path: str | Path) -> Manifest:
    """A manifest from its decoded JSON; ``path`` locates the programs beside it."""
    path = Path(path)
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise ManifestError(f"{path.name} is not an alc manifest (no \"format\": \"{FORMAT}\")")
    version = data.get("version")
    found = _VERSION.fullmatch(version) if isinstance(version, str) else None
    shown = version if isinstance(version, str) and len(version) <= 20 else "(not major.minor)"
    if found is None or int(found.group(1)) != SUPPORTED_MAJOR:
        major = found.group(1) if found else "?"
        raise ManifestError(
            f"{path.name} has manifest format version {shown or '(none)'}, and this runtime reads "
            f"only version {SUPPORTED_MAJOR}.x: recompile the domain with an alc whose manifest "
            f"format is {SUPPORTED_MAJOR}.x, or use a runtime that reads {major}.x")
    minor = int(found.group(2))
    if minor < SCHEMAS_SINCE_MINOR or "schemas" not in data:
        raise ManifestError(f"{path.name} (format {version}) has no belief schemas: they appeared in "
                            f"format {SUPPORTED_MAJOR}.{SCHEMAS_SINCE_MINOR}; recompile the domain")
    check = _Check(path.name)
    folder = path.parent
    program = check.dict(data, "program")
    scenario = data.get("scenario")
    if scenario is not None:
        scenario = check.dict(data, "scenario")
        scenario_program = check.dict(scenario, "program", "scenario")
    relevance = check.dict(data, "relevance")
    calibration = check.dict(data, "calibration")
    threshold = check.number(calibration, "commit_threshold", "calibration")
    if not 0.5 < threshold <= 1:
        check.fail("calibration.commit_threshold", "is not in (0.5, 1]")
    schemas = check.dict(data, "schemas")
    reasoning = data.get("reasoning")
    restoring, rules = None, ()
    if reasoning is not None or minor >= 4:
        reasoning = check.dict(data, "reasoning")
        restoring = check.boolean(reasoning, "restoring", "reasoning")
        rules = tuple(_rule(check, entry) for entry in check.list(reasoning, "rules", "reasoning"))
    return Manifest(
        path=path, name=check.name(data, "name"), version=version,
        program=check.file(folder, program, "program"),
        program_sha256=check.sha256(program, "program"),
        scenario_program=check.file(folder, scenario_program, "scenario.program") if scenario else None,
        scenario_sha256=check.sha256(scenario_program, "scenario.program") if scenario else None,
        current_step=check.natural(scenario, "current_step", "scenario") if scenario else 0,
        parts=tuple(check.name(part, "name", "program.parts") for part in check.list(program, "parts", "program")),
        relevance=Relevance(*(check.name(relevance, key, "relevance") for key in ("part", "changed", "object",
                                                                                 "fluent"))),
        commit_threshold=threshold,
        schemas=MappingProxyType({name: _schema(check, name, schemas[name]) for name in sorted(schemas)}),
        signature=_signature(check, check.dict(data, "signature")),
        sensing=_sensing(check, calibration), restoring=restoring, rules=rules)


def _sensing(check: _Check, calibration: dict) -> Mapping[str, tuple[float, float]]:
    """The calibration's observation model: "" for the defaults, else per fluent."""
    def model(entry: dict, where: str, default: tuple[float, float]) -> tuple[float, float]:
        hit = check.probability(entry, "p_observed_if_true", where) if "p_observed_if_true" in entry else default[0]
        alarm = check.probability(entry, "p_observed_if_false", where) if "p_observed_if_false" in entry \
            else default[1]
        if not hit > alarm:
            check.fail(where, "has p_observed_if_true not above p_observed_if_false")
        return hit, alarm
    found = {"": model(check.dict(calibration, "defaults", "calibration"), "calibration.defaults", (0.9, 0.1))}
    fluents = check.dict(calibration, "fluents", "calibration")
    for name in sorted(fluents):
        if not isinstance(fluents[name], dict) or not _NAME.fullmatch(name):
            check.fail(f"calibration.fluents.{name[:40]}", "is not a fluent's observation model")
        found[name] = model(fluents[name], f"calibration.fluents.{name}", found[""])
    return MappingProxyType(found)


_VERSION = re.compile(r"([0-9]{1,6})\.([0-9]{1,6})")
_NAME = re.compile(r"[a-z_][A-Za-z0-9_']*")
_SORT_NAME = re.compile(r"[a-z_][A-Za-z0-9_']*|-?[0-9]{1,10}")
_SHA256 = re.compile(r"[0-9a-f]{64}")


class _Check:
    """Typed reads of a manifest's keys, each failing with one ManifestError that
    names the manifest and the key."""

    def __init__(self, name: str):
        self.name_of_file = name

    def fail(self, where: str, problem: str):
        raise ManifestError(f"{self.name_of_file} is malformed: {where} {problem}; compile the domain again")

    def get(self, data, key: str, where: str = ""):
        if not isinstance(data, dict) or key not in data:
            self.fail(f"{where}.{key}" if where else key, "is missing")
        return data[key]

    def typed(self, data, key: str, where: str, kind: type, what: str):
        value = self.get(data, key, where)
        if not isinstance(value, kind):
            self.fail(f"{where}.{key}" if where else key, f"is not {what}")
        return value

    def dict(self, data, key: str, where: str = "") -> dict:
        return self.typed(data, key, where, dict, "an object")

    def list(self, data, key: str, where: str = "") -> list:
        return self.typed(data, key, where, list, "a list")

    def boolean(self, data, key: str, where: str = "") -> bool:
        return self.typed(data, key, where, bool, "true or false")

    def number(self, data, key: str, where: str = "") -> float:
        value = self.get(data, key, where)
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            self.fail(f"{where}.{key}" if where else key, "is not a finite number")
        return float(value)

    def probability(self, data, key: str, where: str = "") -> float:
        value = self.number(data, key, where)
        if not 0 < value < 1:
            self.fail(f"{where}.{key}" if where else key, f"is {value:g}, not a probability strictly between 0 and 1")
        return value

    def natural(self, data, key: str, where: str = "") -> int:
        value = self.get(data, key, where)
        if isinstance(value, bool) or not isinstance(value, int) or not 0 <= value < 2 ** 31:
            self.fail(f"{where}.{key}" if where else key, "is not a step (a whole number from 0)")
        return value

    def name(self, data, key: str, where: str = "", pattern=_NAME) -> str:
        value = self.get(data, key, where)
        if not isinstance(value, str) or len(value) > 200 or not pattern.fullmatch(value):
            self.fail(f"{where}.{key}" if where else key, "is not a name")
        return value

    def names(self, data, key: str, where: str = "", pattern=_NAME) -> tuple[str, ...]:
        values = self.list(data, key, where)
        for index, value in enumerate(values):
            if not isinstance(value, str) or len(value) > 200 or not pattern.fullmatch(value):
                self.fail(f"{where}.{key}[{index}]", "is not a name")
        return tuple(values)

    def sha256(self, data, where: str) -> str:
        value = self.get(data, "sha256", where)
        if not isinstance(value, str) or not _SHA256.fullmatch(value):
            self.fail(f"{where}.sha256", "is not a sha256")
        return value

    def file(self, folder: Path, data, where: str) -> Path:
        """A program's path: a plain file name, in the manifest's own folder (never
        absolute, never through `..` or a link that leads out of it)."""
        value = self.get(data, "path", where)
        if not isinstance(value, str) or not value.endswith(".lp") or value != Path(value).name \
                or value in (".lp", "..lp") or "\\" in value or "\0" in value:
            self.fail(f"{where}.path", "is not the file name of a program beside the manifest")
        path = folder / value
        try:
            inside = path.resolve().parent == folder.resolve()
        except (OSError, RuntimeError):
            inside = False
        if not inside:
            self.fail(f"{where}.path", "leads out of the manifest's folder")
        return path


def _rule(check: _Check, entry) -> Rule:
    if not isinstance(entry, dict):
        check.fail("reasoning.rules", "holds an entry that is not an object")
    explains = check.get(entry, "explains", "reasoning.rules")
    if not isinstance(explains, str) or len(explains) > 1000:
        check.fail("reasoning.rules.explains", "is not a literal")
    return Rule(check.name(entry, "name", "reasoning.rules"), check.name(entry, "kind", "reasoning.rules"),
                check.names(entry, "variables", "reasoning.rules", re.compile(r"[A-Z_][A-Za-z0-9_']*")), explains)


def _signature(check: _Check, data: dict) -> Signature:
    sorts = {}
    for entry in check.list(data, "sorts", "signature"):
        name = check.name(entry, "name", "signature.sorts")
        bounds = check.get(entry, "range", "signature.sorts")
        if bounds is not None and (not isinstance(bounds, list) or len(bounds) != 2 or
                                   not all(isinstance(b, int) and not isinstance(b, bool) and abs(b) < 2 ** 31
                                           for b in bounds)):
            check.fail("signature.sorts.range", "is not a pair of integers")
        sorts[name] = Sort(name, check.names(entry, "parents", "signature.sorts"),
                           check.names(entry, "objects", "signature.sorts", _SORT_NAME),
                           tuple(bounds) if bounds is not None else None)

    def predicates(key: str) -> Mapping[str, Predicate]:
        found = {}
        for entry in check.list(data, key, "signature"):
            name = check.name(entry, "name", f"signature.{key}")
            found[name] = Predicate(name, check.name(entry, "kind", f"signature.{key}"),
                                    check.names(entry, "args", f"signature.{key}"))
        return MappingProxyType(found)

    return Signature(MappingProxyType(sorts), predicates("fluents"), predicates("statics"), predicates("actions"))


def _schema(check: _Check, name: str, entry) -> Schema:
    where = f"schemas.{name}"
    if not isinstance(entry, dict):
        check.fail(where, "is not an object")
    action = check.dict(entry, "action", where)
    families = []
    for variable in check.list(entry, "variables", where):
        observation = check.dict(variable, "observation", f"{where}.variables")
        kind = check.name(variable, "kind", f"{where}.variables")
        if kind not in (CATEGORICAL, BERNOULLI):
            check.fail(f"{where}.variables.kind", f"is {kind!r}, not {CATEGORICAL} or {BERNOULLI}")
        categorical = kind == CATEGORICAL
        p_true = check.probability(observation, "p_observed_if_true", f"{where}.variables.observation")
        p_false = check.probability(observation, "p_observed_if_false", f"{where}.variables.observation")
        if not p_true > p_false:
            check.fail(f"{where}.variables.observation", "has p_observed_if_true not above p_observed_if_false")
        families.append(Family(
            fluent=check.name(variable, "fluent", f"{where}.variables"), kind=kind,
            args=check.names(variable, "args", f"{where}.variables"),
            key=check.names(variable, "key", f"{where}.variables") if categorical else (),
            values=check.name(check.dict(variable, "domain", f"{where}.variables"), "sort",
                              f"{where}.variables.domain") if categorical else None,
            p_observed_if_true=p_true, p_observed_if_false=p_false,
            prior_confidence=check.probability(variable, "prior_confidence", f"{where}.variables")))
    relevant = check.dict(entry, "relevant", where)
    return Schema(check.name(action, "name", f"{where}.action"), check.name(action, "kind", f"{where}.action"),
                  check.names(action, "args", f"{where}.action"),
                  check.names(relevant, "fluents", f"{where}.relevant"), tuple(families),
                  tuple(check.name(d, "fluent", f"{where}.derived") for d in check.list(entry, "derived", where)),
                  check.probability(check.dict(entry, "outcome", where), "p_success", f"{where}.outcome"))
