"""Reading a compiled artifact: the manifest JSON and the ASP program beside it.

The runtime reads only what ``alc compile`` wrote; it never imports the compiler.
A manifest of another major format version is refused with a message that says
which versions this runtime reads.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from types import MappingProxyType
from typing import Mapping

FORMAT = "alc-manifest"
SUPPORTED_MAJOR = 1
SCHEMAS_SINCE_MINOR = 1
CATEGORICAL, BERNOULLI = "categorical", "bernoulli"


class ManifestError(Exception):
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
class Manifest:
    """A loaded manifest: where its programs are, and its belief schemas."""

    path: Path
    name: str
    version: str
    program: Path
    scenario_program: Path | None
    parts: tuple[str, ...]
    relevance: Relevance
    commit_threshold: float
    schemas: Mapping[str, Schema]

    def program_text(self) -> str:
        return self.program.read_text(encoding="utf-8")

    def programs(self) -> list[str]:
        """The domain's program, and the scenario's if it was compiled with one."""
        texts = [self.program_text()]
        if self.scenario_program is not None:
            texts.append(self.scenario_program.read_text(encoding="utf-8"))
        return texts

    def schema(self, action: str) -> Schema:
        """The schema of an action, by name or by a ground action such as ``move(rob1,a2)``."""
        name = action.split("(", 1)[0].strip()
        if name not in self.schemas:
            known = ", ".join(sorted(self.schemas))
            raise ManifestError(f"{self.path.name} has no belief schema for `{name}` (it has {known})")
        return self.schemas[name]


def load(path: str | Path) -> Manifest:
    """Read and check a manifest file written by ``alc compile``."""
    path = Path(path)
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except OSError as error:
        raise ManifestError(f"cannot read {path}: {error.strerror or error}") from None
    except json.JSONDecodeError as error:
        raise ManifestError(f"{path} is not JSON: {error.msg} at line {error.lineno}") from None
    return parse(data, path)


def parse(data: dict, path: str | Path) -> Manifest:
    """A manifest from its decoded JSON; ``path`` locates the programs beside it."""
    path = Path(path)
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise ManifestError(f"{path.name} is not an alc manifest (no \"format\": \"{FORMAT}\")")
    version = str(data.get("version", ""))
    major, _, minor = version.partition(".")
    if not major.isdigit() or int(major) != SUPPORTED_MAJOR:
        raise ManifestError(
            f"{path.name} has manifest format version {version or '(none)'}, and this runtime reads "
            f"only version {SUPPORTED_MAJOR}.x: recompile the domain with an alc whose manifest "
            f"format is {SUPPORTED_MAJOR}.x, or use a runtime that reads {major or '?'}.x")
    if not minor.isdigit() or int(minor) < SCHEMAS_SINCE_MINOR or "schemas" not in data:
        raise ManifestError(f"{path.name} (format {version}) has no belief schemas: they appeared in "
                            f"format {SUPPORTED_MAJOR}.{SCHEMAS_SINCE_MINOR}; recompile the domain")
    try:
        folder = path.parent
        scenario = data.get("scenario")
        relevance = data["relevance"]
        schemas = {name: _schema(entry) for name, entry in sorted(data["schemas"].items())}
        return Manifest(
            path=path, name=data["name"], version=version,
            program=folder / data["program"]["path"],
            scenario_program=folder / scenario["program"]["path"] if scenario else None,
            parts=tuple(p["name"] for p in data["program"]["parts"]),
            relevance=Relevance(relevance["part"], relevance["changed"], relevance["object"],
                                relevance["fluent"]),
            commit_threshold=float(data["calibration"]["commit_threshold"]),
            schemas=MappingProxyType(schemas))
    except (KeyError, TypeError, ValueError) as error:
        raise ManifestError(f"{path.name} is malformed for format {version}: {error!r}") from None


def _schema(entry: dict) -> Schema:
    action = entry["action"]
    families = []
    for variable in entry["variables"]:
        observation = variable["observation"]
        categorical = variable["kind"] == CATEGORICAL
        families.append(Family(
            fluent=variable["fluent"], kind=variable["kind"], args=tuple(variable["args"]),
            key=tuple(variable["key"]) if categorical else (),
            values=variable["domain"]["sort"] if categorical else None,
            p_observed_if_true=float(observation["p_observed_if_true"]),
            p_observed_if_false=float(observation["p_observed_if_false"]),
            prior_confidence=float(variable["prior_confidence"])))
    return Schema(action["name"], action["kind"], tuple(action["args"]),
                  tuple(entry["relevant"]["fluents"]), tuple(families),
                  tuple(d["fluent"] for d in entry["derived"]),
                  float(entry["outcome"]["p_success"]))
