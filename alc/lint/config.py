"""Which rules `alc lint` applies: `[tool.alc.lint]` in the nearest pyproject.toml
that has that table, overridden by the command line.

    [tool.alc.lint]
    select = ["W"]                      # code prefixes; default: every rule
    ignore = ["W202"]                   # code prefixes to leave out
    max-steps = 12                      # the longest plan W501 looks for
    [tool.alc.lint.per-file-ignores]
    "domains/blocks/*.al" = ["W105"]    # globs relative to the pyproject.toml

Prefixes work as ruff's: `W2` is every W2xx code, `ALL` every code. An ignored
prefix wins over a selected one. Syntax errors (S codes) are always reported.
Reading the file needs Python 3.11's tomllib (or the `tomli` package on 3.10).
A pyproject.toml that cannot be used is L101, at its line and column where it has
one (nested too deeply, `tool` not a table, max-steps beyond MAX_STEPS).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, replace
from fnmatch import fnmatch
from pathlib import Path, PurePosixPath

from alc import ast
from alc.check import MAX_STEPS
from alc.datafile import decode, toml_module
from alc.diagnostics import CODES, Diagnostic, Diagnostics
from alc.errors import AlcError

DEFAULT_MAX_STEPS = 12
KEYS = frozenset({"select", "ignore", "per-file-ignores", "max-steps"})


class ConfigError(AlcError):
    """A configuration or option that cannot be used: a usage error (exit 2). In
    a file, ``span`` says where (``diagnostic`` is then L101)."""

    def __init__(self, message: str, span: ast.Span | None = None):
        super().__init__(message)
        self.span = span

    @property
    def diagnostic(self) -> Diagnostic:
        return Diagnostics().report("invalid-configuration", self.span, str(self))


def _located(path: Path, text: str, key: str, message: str) -> ConfigError:
    """A ConfigError at the first line that sets ``key`` (else at line 1)."""
    found = re.search(rf"(?m)^[ \t]*\"?{re.escape(key)}\"?[ \t]*=", text)
    if not found:
        return ConfigError(message, ast.Span(str(path), 1, 1, 1, 1 + len(key)))
    indent = len(found[0]) - len(found[0].lstrip())
    return ConfigError(message, ast.span_at(str(path), text, found.start() + indent, len(key)))


@dataclass(frozen=True)
class LintConfig:
    select: tuple[str, ...] = ("ALL",)
    ignore: tuple[str, ...] = ()
    per_file_ignores: tuple[tuple[str, tuple[str, ...]], ...] = ()
    max_steps: int = DEFAULT_MAX_STEPS
    root: Path | None = None            # the folder per-file globs are relative to
    source: Path | None = None          # the pyproject.toml read, if any

    def enabled(self, code: str, path: str | None = None) -> bool:
        """Whether a diagnostic of ``code``, in the file ``path``, is reported."""
        if code.startswith("S"):
            return True
        if not any(_matches(code, p) for p in self.select):
            return False
        ignored = self.ignore + (self._file_ignores(path) if path else ())
        return not any(_matches(code, p) for p in ignored)

    def keep(self, diagnostics) -> list[Diagnostic]:
        return [d for d in diagnostics if self.enabled(d.code, d.span.path if d.span else None)]

    def _file_ignores(self, path: str) -> tuple[str, ...]:
        if not self.per_file_ignores:
            return ()
        where = Path(path).resolve()
        try:
            relative = where.relative_to(self.root.resolve()) if self.root else Path(path)
        except ValueError:
            relative = Path(path)
        text = relative.as_posix()
        out: list[str] = []
        for pattern, codes in self.per_file_ignores:
            if fnmatch(text, pattern) or PurePosixPath(text).match(pattern):
                out.extend(codes)
        return tuple(out)

    def with_options(self, select: str | None = None, ignore: str | None = None,
                     max_steps: int | None = None) -> "LintConfig":
        """The command line's options over the configuration: --select replaces
        the selection, --ignore adds to what is ignored."""
        changed = {}
        if select is not None:
            changed["select"] = prefixes(select, "--select")
        if ignore is not None:
            changed["ignore"] = self.ignore + prefixes(ignore, "--ignore")
        if max_steps is not None:
            changed["max_steps"] = max_steps
        return replace(self, **changed)


def _matches(code: str, prefix: str) -> bool:
    return prefix == "ALL" or code.startswith(prefix)


def prefixes(value, where: str) -> tuple[str, ...]:
    """Code prefixes from `W2,W301` or a list; each must name at least one code."""
    items = value.split(",") if isinstance(value, str) else value
    if not isinstance(items, (list, tuple)):
        raise ConfigError(f"{where}: expected a list of code prefixes")
    out = []
    for item in items:
        if not isinstance(item, str):
            raise ConfigError(f"{where}: `{item!r}` is not a code prefix")
        item = item.strip().upper()
        if not item:
            continue
        if item != "ALL" and not any(code.startswith(item) for code in CODES):
            raise ConfigError(f"{where}: `{item}` is the prefix of no rule code (see docs/lint.md)")
        out.append(item)
    return tuple(out)


def find_pyproject(start: Path) -> Path | None:
    """The nearest pyproject.toml at or above ``start`` with a [tool.alc.lint] table."""
    start = start.resolve()
    folder = start if start.is_dir() else start.parent
    for candidate in (folder, *folder.parents):
        path = candidate / "pyproject.toml"
        if path.is_file():
            data, text = _read_toml(path)
            tool = data.get("tool", {})
            if not isinstance(tool, dict):
                raise _located(path, text, "tool", "`tool` must be a table")
            if isinstance(tool.get("alc"), dict) and "lint" in tool["alc"]:
                return path
    return None


def _read_toml(path: Path) -> tuple[dict, str]:
    """The file's data and its text."""
    try:
        toml_module()
    except ImportError:  # Python 3.10 without tomli
        raise ConfigError("reading [tool.alc.lint] needs Python 3.11 (tomllib) or the tomli package") from None
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as error:
        raise ConfigError(f"{path}: cannot read it: {error}") from None
    data, problem = decode(text, toml=True)
    if problem is not None:
        raise ConfigError(problem.message, ast.Span(str(path), problem.line, problem.column, problem.line, problem.column + 1))
    return data, text


def load_config(start: Path | None = None, path: Path | None = None) -> LintConfig:
    """The configuration of the pyproject.toml ``path``, or of the nearest one
    above ``start`` (default: the current folder); the defaults if there is none."""
    path = path or find_pyproject(start or Path.cwd())
    if path is None:
        return LintConfig()
    data, text = _read_toml(path)
    tool = data.get("tool", {})
    if not isinstance(tool, dict):
        raise _located(path, text, "tool", "`tool` must be a table")
    alc = tool.get("alc", {})
    table = alc.get("lint", {}) if isinstance(alc, dict) else None
    if not isinstance(table, dict):
        raise _located(path, text, "lint", "[tool.alc.lint] must be a table")
    unknown = sorted(set(table) - KEYS)
    if unknown:
        raise ConfigError(f"{path}: unknown key(s) in [tool.alc.lint]: {', '.join(unknown)}"
                          f" (known: {', '.join(sorted(KEYS))})")
    where = f"{path} [tool.alc.lint]"
    per_file = table.get("per-file-ignores", {})
    if not isinstance(per_file, dict):
        raise ConfigError(f"{where}: per-file-ignores must be a table of glob = [codes]")
    max_steps = table.get("max-steps", DEFAULT_MAX_STEPS)
    if not isinstance(max_steps, int) or isinstance(max_steps, bool) or max_steps < 0:
        raise _located(path, text, "max-steps", "[tool.alc.lint] max-steps must be a whole number >= 0")
    if max_steps > MAX_STEPS:
        # Each step is grounded: a million took lint over 100 s.
        raise _located(path, text, "max-steps", f"[tool.alc.lint] max-steps is {max_steps}, but alc plans "
                       f"at most {MAX_STEPS} steps")
    return LintConfig(
        select=prefixes(table.get("select", ["ALL"]), f"{where} select"),
        ignore=prefixes(table.get("ignore", []), f"{where} ignore"),
        per_file_ignores=tuple((glob, prefixes(codes, f"{where} per-file-ignores")) for glob, codes in per_file.items()),
        max_steps=max_steps, root=path.parent, source=path)
