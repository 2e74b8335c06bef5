"""The compiler's stages, in order, each a plain function from one form to the next:

    read -> parse -> check -> lower -> render

``compile_files`` runs them and either returns a ``Compiled`` artifact or raises
``CompileFailed`` with every diagnostic found (and the sources to quote them).
"""

from __future__ import annotations

import codecs
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from alc import ast
from alc.check import Model, check
from alc.diagnostics import CompileFailed, Diagnostics
from alc.emit import Program, manifest, manifest_text, render_domain, render_scenario
from alc.lower import Lowered, lower_domain, lower_scenario
from alc.parse import collector_paused, parse
from alc.relevance import lower_relevance
from alc.schema import Calibration, find_calibration, read_calibration


@dataclass
class Compiled:
    model: Model
    domain: Program
    scenario: Program | None
    lowered_domain: Lowered
    lowered_scenario: Lowered | None
    sources: dict[str, str] = field(default_factory=dict)
    calibration: Calibration | None = None

    @property
    def name(self) -> str:
        return Path(self.model.domain.path).stem

    @property
    def scenario_name(self) -> str | None:
        return Path(self.model.documents[-1].path).stem if self.scenario else None

    def programs(self) -> list[str]:
        """The ASP texts to load into one clingo control."""
        return [self.domain.text] + ([self.scenario.text] if self.scenario else [])

    def manifest(self) -> dict[str, Any]:
        name = self.scenario_name
        scenario = (name, self.scenario) if self.scenario and name is not None else None
        return manifest(self.model, self.name, self.domain, scenario, self.lowered_scenario,
                        self.calibration)

    def manifest_text(self) -> str:
        """The manifest as `alc compile` writes it (alc.emit.manifest_text)."""
        return manifest_text(self.manifest())


def read(path: str | Path, diagnostics: Diagnostics) -> str | None:
    """A source file's text, or a diagnostic saying why it cannot be read. A byte
    order mark at the start, which editors on Windows write, is dropped, so that
    columns are counted as the editor shows them; ``parse`` reports what no AL
    file may hold (S108)."""
    path = str(path)
    try:
        data = Path(path).read_bytes()
    except OSError as error:
        diagnostics.report("unreadable-file", ast.Span(path, 1, 1, 1, 1),
                           f"cannot read the file: {error.strerror or error}")
        return None
    if data.startswith(codecs.BOM_UTF8):
        data = data[len(codecs.BOM_UTF8):]
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as error:
        diagnostics.report("unreadable-file", ast.span_at(path, data, error.start),
                           "the file is not UTF-8 text")
        return None


def parse_file(path: str | Path, diagnostics: Diagnostics) -> ast.Document | None:
    text = read(path, diagnostics)
    return None if text is None else parse(text, str(path), diagnostics)


def compile_files(domain_path: str | Path, scenario_path: str | Path | None = None,
                  calibration_path: str | Path | None = None) -> Compiled:
    """Compile a domain (and scenario): every stage, or CompileFailed with every
    diagnostic found."""
    # A compile builds hundreds of thousands of small objects that all live until
    # the end: the cyclic collector would scan them again and again (about a third
    # of the time of a 10,000-law compile) and find nothing to free.
    with collector_paused():
        return _compile_files(domain_path, scenario_path, calibration_path)


def _compile_files(domain_path: str | Path, scenario_path: str | Path | None = None,
                   calibration_path: str | Path | None = None) -> Compiled:
    """Compile a domain (and a scenario). The belief calibration is ``calibration_path``,
    or else ``<domain>.calibration.json`` / ``.toml`` beside the domain, if present."""
    diagnostics = Diagnostics()
    domain = parse_file(domain_path, diagnostics)
    scenario = parse_file(scenario_path, diagnostics) if scenario_path is not None else None
    documents = [d for d in (domain, scenario) if d is not None]
    sources = {d.path: d.text for d in documents}
    if domain is None or (scenario_path is not None and scenario is None) or diagnostics.has_errors:
        raise CompileFailed(diagnostics, sources)
    model = check(domain, scenario, diagnostics)
    if diagnostics.has_errors:
        raise CompileFailed(diagnostics, sources)
    calibration = None
    calibration_path = calibration_path or find_calibration(domain_path)
    if calibration_path is not None:
        calibration, text = read_calibration(calibration_path, model, diagnostics)
        if text is not None:
            sources[str(calibration_path)] = text
        if diagnostics.has_errors:
            raise CompileFailed(diagnostics, sources)
    return build(model, sources, calibration)


def build(model: Model, sources: dict[str, str], calibration: Calibration | None = None) -> Compiled:
    """The last stages, lower and render, of a checked model (a scenario's too)."""
    lowered = lower_domain(model)
    program = render_domain(model, lowered, lower_relevance(model))
    lowered_scenario = scenario_program = None
    if model.has_scenario:
        lowered_scenario = lower_scenario(model)
        scenario_program = render_scenario(model, lowered_scenario)
    return Compiled(model, program, scenario_program, lowered, lowered_scenario, sources, calibration)
