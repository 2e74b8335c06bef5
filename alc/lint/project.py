"""Which files `alc lint` reads, and what each one is.

A file that declares sorts, statics, fluents or actions is a domain. Any other
`.al` file (objects, static facts, initially, history, goal) is a scenario of the
domain in the same folder; in a folder of several domains, of each domain that
it checks against without errors (`alc lint --domain FILE` names one). A
domain is linted together with the scenarios beside it: their objects and what
they mention count as uses, and the clingo-checked rules also try the domain with
each scenario's objects.

Texts held in memory (an editor's unsaved buffers) take the place of the files
on disk. Parsing is cached on (text, path), so re-linting one edited file
re-parses only that file.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

from alc import ast
from alc.check import check
from alc.diagnostics import Diagnostic, Diagnostics
from alc.parse import parse
from alc.pipeline import read

DOMAIN_ITEMS = (ast.SortDecl, ast.RangeSort, ast.SignatureDecl)
_COMMENT = re.compile(r"%\*(?:.|\n)*?\*%|%[^\n]*")
_DECLARING = re.compile(r"\b(?:sorts|statics|fluents|actions)\b")


@dataclass(frozen=True)
class Source:
    """One file: its text (None if unreadable), what parsed, and the parser's diagnostics."""

    path: str
    text: str | None
    document: ast.Document | None
    diagnostics: tuple[Diagnostic, ...]

    @property
    def has_errors(self) -> bool:
        return self.document is None or any(d.severity == "error" for d in self.diagnostics)

    @property
    def is_domain(self) -> bool:
        if self.document is not None and any(isinstance(i, DOMAIN_ITEMS) for i in self.document.items):
            return True
        # A domain whose declarations all failed to parse is still a domain.
        return self.text is not None and bool(_DECLARING.search(_COMMENT.sub("", self.text)))


@lru_cache(maxsize=256)
def _parse(text: str, path: str) -> tuple[ast.Document, tuple[Diagnostic, ...]]:
    diagnostics = Diagnostics()
    document = parse(text, path, diagnostics)
    return document, tuple(diagnostics.items)


def parse_text(text: str, path: str) -> Source:
    document, diagnostics = _parse(text, path)
    return Source(path, text, document, diagnostics)


def normal(path) -> str:
    return str(Path(path))


class Workspace:
    """The sources of one lint run, each read and parsed once."""

    def __init__(self, overlays: dict[str, str] | None = None):
        self.overlays = {normal(p): t for p, t in (overlays or {}).items()}
        self._sources: dict[str, Source] = {}
        self._fit: dict[tuple[str, str], bool] = {}

    def source(self, path) -> Source:
        path = normal(path)
        if path not in self._sources:
            if path in self.overlays:
                self._sources[path] = parse_text(self.overlays[path], path)
            else:
                diagnostics = Diagnostics()
                text = read(path, diagnostics)
                self._sources[path] = (Source(path, None, None, tuple(diagnostics.items)) if text is None
                                       else parse_text(text, path))
        return self._sources[path]

    def texts(self) -> dict[str, str]:
        """The text of every source read so far, by path (for rendering)."""
        return {path: s.text for path, s in self._sources.items() if s.text is not None}

    def folder(self, path) -> list[str]:
        """The `.al` files beside ``path`` (in memory or on disk), sorted."""
        parent = Path(normal(path)).parent
        found = {normal(p) for p in parent.glob("*.al") if p.is_file()} if parent.is_dir() else set()
        found |= {p for p in self.overlays if Path(p).parent == parent}
        return sorted(found)

    def domains_beside(self, path) -> list[str]:
        return [p for p in self.folder(path) if self.source(p).is_domain]

    def domains_of(self, scenario) -> list[str]:
        """The domains of a scenario: the one domain file in its folder, or, in a
        folder of several, each one the scenario checks against without errors."""
        domains = self.domains_beside(scenario)
        if len(domains) <= 1:
            return domains
        return [d for d in domains if self._fits(d, normal(scenario))]

    def _fits(self, domain: str, scenario: str) -> bool:
        key = (domain, scenario)
        if key not in self._fit:
            d, s = self.source(domain), self.source(scenario)
            diagnostics = Diagnostics()
            if not (d.has_errors or s.has_errors):
                check(d.document, s.document, diagnostics)
            self._fit[key] = not (d.has_errors or s.has_errors or diagnostics.has_errors)
        return self._fit[key]

    def scenarios_of(self, domain) -> list[Source]:
        """The scenarios beside a domain whose domain it is."""
        domain = normal(domain)
        return [self.source(p) for p in self.folder(domain)
                if p != domain and not self.source(p).is_domain and domain in self.domains_of(p)]


def files_under(paths) -> list[str]:
    """The files named, and every `.al` file below the folders named, in order."""
    out: dict[str, None] = {}
    for path in paths:
        path = Path(path)
        if path.is_dir():
            for found in sorted(path.rglob("*.al")):
                if found.is_file():
                    out[normal(found)] = None
        else:
            out[normal(path)] = None
    return list(out)
