"""The three outputs of `alc lint`, and the command itself.

    text    the renderer every alc command uses (path:line:col: CODE name: message,
            the source line with carets, help:), then a count
    json    a list of ruff-shaped objects: code, name, message, severity, help,
            filename, location {row, column}, end_location
    github  one GitHub Actions workflow command per diagnostic
            (`::warning title=...,file=...,line=...::message`)

Exit codes as ruff's: 0 clean, 1 diagnostics reported, 2 usage error; 3 when
the deadline (`--time-limit`) comes first.
"""

from __future__ import annotations

from pathlib import Path

from alc.diagnostics import ERROR, Diagnostic, dumps, render, render_all

FORMATS = ("text", "json", "github")


def text(diagnostics: list[Diagnostic], sources: dict[str, str], files: int) -> str:
    if not diagnostics:
        return f"alc lint: {files} file(s) checked, all clean"
    errors = sum(1 for d in diagnostics if d.severity == ERROR)
    warnings = len(diagnostics) - errors
    return (render_all(diagnostics, sources)
            + f"\n\nalc lint: {files} file(s) checked: {errors} error(s), {warnings} warning(s)")


def _escape_data(value: str) -> str:
    return value.replace("%", "%25").replace("\r", "%0D").replace("\n", "%0A")


def _escape_property(value: str) -> str:
    return _escape_data(value).replace(":", "%3A").replace(",", "%2C")


def github(diagnostics: list[Diagnostic]) -> str:
    lines = []
    for d in diagnostics:
        level = "error" if d.severity == ERROR else "warning"
        properties = [f"title={_escape_property(f'alc ({d.code} {d.name})')}"]
        where = ""
        if d.span is not None:
            s = d.span
            properties += [f"file={_escape_property(s.path)}", f"line={s.line}", f"col={s.column}",
                           f"endLine={s.end_line}", f"endColumn={s.end_column}"]
            where = f"{s.path}:{s.line}:{s.column}: "
        message = f"{where}{d.code} {d.name}: {d.message}" + (f" (help: {d.help})" if d.help else "")
        lines.append(f"::{level} {','.join(properties)}::{_escape_data(message)}")
    return "\n".join(lines)


def run(paths: list[Path], format: str = "text", select: str | None = None, ignore: str | None = None,
        max_steps: int | None = None, domain: Path | None = None, config: Path | None = None,
        echo=print, echo_err=print, deadline: float | None = None) -> int:
    """`alc lint`: lint, print in ``format``, and return the exit code."""
    from alc.lint import ConfigError, Linter, load_config
    from alc.lint.project import files_under
    from alc.solve import TimeLimit
    from alc.stop import TIME_LIMIT, TIME_LIMIT_MESSAGE

    if format not in FORMATS:
        echo_err(f"alc lint: --format must be one of {', '.join(FORMATS)}, not `{format}`")
        return 2
    try:
        start = Path(paths[0]) if paths else None
        settings = load_config(start, config).with_options(select, ignore, max_steps)
    except ConfigError as error:
        if error.span is None:
            echo_err(f"alc lint: {error}")
        else:
            echo_err(render(error.diagnostic, _text_of(error.span.path)))
        return 2
    linter = Linter(settings, deadline=deadline)
    try:
        found = linter.lint_paths(paths, domain)
    except TimeLimit:
        echo_err(TIME_LIMIT_MESSAGE)
        return TIME_LIMIT
    if format == "json":
        echo(dumps(found))
    elif format == "github":
        if found:
            echo(github(found))
    else:
        echo(text(found, linter.sources, len(files_under(paths))))
    return 1 if found else 0


def _text_of(path: str) -> dict[str, str]:
    try:
        return {path: Path(path).read_text(encoding="utf-8")}
    except (OSError, UnicodeDecodeError):
        return {}
