"""`alc lint`: every diagnostic of the compiler's checks, and warnings that need
the whole domain (W codes, alc/lint/registry.py; one page each in docs/lint.md).

The stages, in order, for each file (alc/lint/project.py says which files are
domains and which scenarios):

    domain:   parse -> check -> declarations (W1, usage.py) -> law shapes (W2, shape.py)
              -> states, with clingo (W201, W3, W401-W403, states.py)
    scenario: parse -> check with its domain -> objects, singletons, goals (W105,
              W202, W404) -> plan or history (W501, W502, scenario.py)

A file with errors stops after the stage that found them.

API (also what the language server calls):

    lint_paths(paths, config=None, domain=None, deadline=None) -> list[Diagnostic]
        Files and folders (every `.al` file below), as `alc lint` does.
        ``domain`` is the domain file to lint scenarios with, instead of the one
        beside them. ``deadline`` (a ``time.monotonic()`` value): what runs
        clingo raises alc.solve.TimeLimit once it has come.

    lint_source(text, path, domain_text=None, domain_path=None, config=None,
                semantic=True, deadline=None) -> list[Diagnostic]
        One document from memory, e.g. an editor's unsaved buffer at ``path``. A
        domain is linted with the scenarios beside ``path`` on disk; a scenario
        with ``domain_text`` (at ``domain_path``) if given, else with the domain
        file beside it (``domain_path`` alone reads that file). ``semantic=False``
        leaves out what runs clingo (W201, which clingo confirms, W3, W401-W403,
        W5), for re-checking on every keystroke. Only diagnostics about ``path`` are
        returned.

    Linter(config, overlays, semantic, deadline).lint_file(path) / .lint_paths(paths)
        The same with the sources kept (``.sources``, for rendering).

``config`` is an ``alc.lint.config.LintConfig`` (``load_config()`` reads
pyproject.toml); None means every rule. Diagnostics come sorted by file and
position, each once.
"""

from __future__ import annotations

from alc import ast
from alc.check import check
from alc.diagnostics import CODES, Diagnostic, Diagnostics
from alc.solve import SolveError

from alc.lint import registry  # noqa: F401  (registers the W codes)
from alc.lint.config import ConfigError, LintConfig, load_config
from alc.lint.project import Workspace, files_under, normal
from alc.lint.scenario import check_goals, check_outcome
from alc.lint.shape import check_singletons, conflicts
from alc.lint.states import ProbeError, check_states
from alc.lint.usage import check_declarations, gather, unused_object

__all__ = ["ConfigError", "LintConfig", "Linter", "lint_paths", "lint_source", "load_config"]


class Linter:
    """One lint run: the sources it read, and the configuration it applies."""

    def __init__(self, config: LintConfig | None = None, overlays: dict[str, str] | None = None,
                 semantic: bool = True, deadline: float | None = None):
        self.config = config or LintConfig()
        self.deadline = deadline
        self.workspace = Workspace(overlays)
        self.semantic = semantic
        self._done: dict[str, list[Diagnostic]] = {}

    @property
    def sources(self) -> dict[str, str]:
        return self.workspace.texts()

    def lint_paths(self, paths, domain=None) -> list[Diagnostic]:
        found: list[Diagnostic] = []
        for path in files_under(paths):
            found.extend(self.lint_file(path, domain))
        return _tidy(self.config.keep(found))

    def lint_file(self, path, domain=None) -> list[Diagnostic]:
        path = normal(path)
        if path not in self._done:
            source = self.workspace.source(path)
            if source.is_domain:  # ``domain`` is for scenarios only
                self._done[path] = self._domain(path)
            else:
                self._done[path] = self._scenario(path, normal(domain) if domain else None)
        return self._done[path]

    def _enabled(self, prefix: str, path: str) -> bool:
        """Whether any rule under the prefix is on for the file: a stage whose
        rules are all off is not run."""
        return any(code.startswith(prefix) and self.config.enabled(code, path) for code in CODES)

    def _domain(self, path: str) -> list[Diagnostic]:
        source = self.workspace.source(path)
        out = Diagnostics(list(source.diagnostics))
        if source.has_errors:
            return out.items
        model = check(source.document, None, out)
        if out.has_errors:
            return out.items
        scenarios = [s.document for s in self.workspace.scenarios_of(path) if s.document is not None]
        if self._enabled("W1", path) or self._enabled("W403", path):
            check_declarations(model, scenarios, out)
        if self._enabled("W202", path):
            check_singletons(source.document, model.signature, out)
        found = conflicts(model) if self._enabled("W201", path) else []
        if self.semantic and (found or self._enabled("W3", path) or self._enabled("W4", path)):
            try:
                check_states(source.document, model, scenarios, found, out, self.deadline)
            except ProbeError as error:
                out.report("clingo-message", None, "clingo refused the lint probe: " + "; ".join(error.messages))
        return out.items

    def _scenario(self, path: str, domain: str | None) -> list[Diagnostic]:
        source = self.workspace.source(path)
        out = Diagnostics(list(source.diagnostics))
        domains = [domain] if domain else self.workspace.domains_of(path)
        if not domains:
            count = len(self.workspace.domains_beside(path))
            where = ("holds no domain file" if count == 0 else
                     f"holds {count} domain files, and it checks against none of them without errors")
            out.report("scenario-without-domain", ast.Span(path, 1, 1, 1, 1),
                       f"this file declares no sorts, fluents or actions, so it is a scenario, but its folder {where}",
                       help="put it beside its domain, or name the domain with `alc lint --domain FILE`")
            return out.items
        for domain in domains:
            self._with_domain(path, domain, out)
        return out.items

    def _with_domain(self, path: str, domain: str, out: Diagnostics) -> None:
        source = self.workspace.source(path)
        domain_source = self.workspace.source(domain)
        out.extend(domain_source.diagnostics)
        if source.has_errors or domain_source.has_errors:
            return
        found = Diagnostics()
        model = check(domain_source.document, source.document, found)
        out.extend(found)
        if found.has_errors:
            return
        if self._enabled("W105", path):
            sig = model.signature
            uses = gather(sig, model.documents)
            reachable = {s for p in sig.predicates.values() for s in p.args} | uses.tested_sorts
            for constant in sig.constants.values():
                if constant.span.path == path:
                    unused_object(sig, constant, reachable, uses.named, out)
        if self._enabled("W202", path):
            check_singletons(source.document, model.signature, out)
        if self._enabled("W404", path):
            check_goals(model, out)
        if self.semantic and self._enabled("W5", path):
            try:
                check_outcome(model, self.config.max_steps, out, self.deadline)
            except SolveError as error:
                out.report("clingo-message", None, f"clingo refused the program of {path}: "
                           + "; ".join(error.messages))


def _tidy(diagnostics) -> list[Diagnostic]:
    return sorted(dict.fromkeys(diagnostics), key=Diagnostic.sort_key)


def lint_paths(paths, config: LintConfig | None = None, domain=None,
               deadline: float | None = None) -> list[Diagnostic]:
    """Lint files and folders; see the module's docstring."""
    return Linter(config, deadline=deadline).lint_paths(paths, domain)


def lint_source(text: str, path: str, domain_text: str | None = None, domain_path: str | None = None,
                config: LintConfig | None = None, semantic: bool = True,
                deadline: float | None = None) -> list[Diagnostic]:
    """Lint one document held in memory; see the module's docstring."""
    path = normal(path)
    overlays = {path: text}
    if domain_text is not None:
        domain_path = normal(domain_path or "<domain>.al")
        overlays[domain_path] = domain_text
    linter = Linter(config, overlays, semantic, deadline)
    found = linter.lint_file(path, domain_path)
    return _tidy(d for d in linter.config.keep(found) if d.span is None or normal(d.span.path) == path)
