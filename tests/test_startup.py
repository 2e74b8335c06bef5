"""What starting `alc` costs: reading a command line imports no part of alc that
the command does not run; `alc --help` (alc/usage.py) prints what typer prints
without importing typer; and a plain command line read without typer's coercion
(alc/fastcli.py) is read as typer reads it."""

from __future__ import annotations

import enum
import inspect
import json
import os
import subprocess
import sys
import typing
from pathlib import Path

import pytest
from hypothesis import given, settings, strategies as st
from typer.main import get_command
from typer.testing import CliRunner

from alc import fastcli, usage
from alc.cli import app
from helpers import RESTAURANT, ROOT

# What no command needs before it runs: the compiler, the solver, lint, the
# language server, the runtime, the experiment, and the libraries they bring.
HEAVY = {"lark", "jinja2", "numpy", "clingo", "pydantic", "rich", "pygls", "markdown_it", "scipy",
         "alc.ast", "alc.diagnostics", "alc.parse", "alc.declare", "alc.check", "alc.lower", "alc.emit",
         "alc.pipeline", "alc.explain", "alc.history", "alc.solve", "alc.guard", "alc.relevance", "alc.schema",
         "alc.lint", "alc.lsp", "alc.runtime", "alc.experiment.store", "alc.experiment.tasks",
         "alc.experiment.execute", "alc.experiment.maps"}


def _fresh(script: str, **env) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, cwd=ROOT,
                          env=dict(os.environ, **env), timeout=120)


def test_reading_the_command_line_imports_no_command():
    done = _fresh("import json, sys\n"
                  "import alc.cli\n"
                  "print(json.dumps(sorted(sys.modules)))\n")
    assert done.returncode == 0, done.stderr
    loaded = json.loads(done.stdout)
    leaked = sorted(m for m in loaded if m in HEAVY or m.split(".")[0] in HEAVY
                    or any(m.startswith(h + ".") for h in HEAVY))
    assert not leaked, leaked
    assert "typer" in loaded   # the command line is still typer's


def test_the_top_level_help_imports_no_typer():
    done = subprocess.run([sys.executable, "-X", "importtime", "-m", "alc", "--help"], capture_output=True,
                          text=True, cwd=ROOT, env=dict(os.environ, COLUMNS="100"), timeout=120)
    assert done.returncode == 0, done.stderr
    imported = {line.rsplit("|", 1)[-1].strip() for line in done.stderr.splitlines() if "|" in line}
    assert "alc.usage" in imported
    assert not {m for m in imported if m.split(".")[0] in ("typer", "click", "rich") or m in HEAVY}
    assert done.stdout.startswith("Usage: python -m alc [OPTIONS] COMMAND [ARGS]...\n")


def test_the_kept_help_is_what_typer_prints():
    assert usage.rendered() == usage.TEXT, ("alc/usage.py's TEXT is not what typer prints for `alc --help`: "
                                            "paste the output of `python -m alc.usage` into it")


def _help(entry: str, program: str, columns: int) -> subprocess.CompletedProcess:
    """`alc --help` through ``entry`` (alc.stop, the command's entry point, or
    alc.cli, typer alone) as a program named ``program``."""
    return _fresh(f"import sys\nsys.argv = [{program!r}, '--help']\nfrom {entry} import main\nmain()\n",
                  COLUMNS=str(columns))


@pytest.mark.parametrize("columns", [80, 132, 79, 50])
@pytest.mark.parametrize("program", ["alc", "x" * usage.LONGEST_PROGRAM_NAME,
                                     "a-program-name-so-long-that-click-wraps-the-usage-line-after-it"])
def test_the_help_is_the_same_either_way(columns, program):
    kept, typer_s = _help("alc.stop", program, columns), _help("alc.cli", program, columns)
    assert kept.returncode == typer_s.returncode == 0, (kept.stderr, typer_s.stderr)
    assert kept.stdout == typer_s.stdout and kept.stderr == typer_s.stderr == ""
    assert kept.stdout.startswith(f"Usage: {program} ")


def test_only_the_plain_top_level_help_is_kept():
    for arguments in ([], ["plan", "--help"], ["--help", "plan"], ["--hel"], ["-h"], ["--help", "--help"]):
        assert not usage.answers(arguments), arguments


@pytest.mark.parametrize("command", ["compile", "plan", "explain", "query", "schema", "lint", "run",
                                     "experiment", "lsp"])
def test_every_command_has_its_help(command):
    result = CliRunner().invoke(app, [command, "--help"])
    assert result.exit_code == 0, result.output
    assert result.stdout.startswith(f"Usage: root {command} [OPTIONS]")
    assert "--help" in result.stdout and "Traceback" not in result.output


def test_bench_startup_quick():
    done = subprocess.run([sys.executable, "-m", "bench.bench_startup", "--quick", "--json"], capture_output=True,
                          text=True, cwd=ROOT, timeout=300)
    assert done.returncode == 0, done.stderr
    report = json.loads(done.stdout)
    assert report["benchmark"] == "bench_startup" and report["quick"] and "load" in report["provenance"]
    result = report["details"]
    assert result["rounds"] == 3
    for name in ("floor", "clingo", "help", "plan"):
        entry = result["commands"][name]
        assert 0 < entry["wall"]["min"] <= entry["wall"]["median"] <= entry["wall"]["max"]
        assert entry["cpu"]["median"] > 0
    figures = {(f["target"], f["name"]): f for f in report["figures"]}
    for target, limit in (("`alc --help` within 1.3x", 1.3), ("`alc plan` on Example 1 within 1.6x", 1.6)):
        [cpu] = [f for (t, n), f in figures.items() if t.startswith(target) and n.startswith("CPU")]
        assert cpu["limit"] == limit and cpu["value"] > 0 and cpu["unit"] == "x"


# --- a plain command line without typer's coercion (alc/fastcli.py) -----------------------


DOMAIN = str(RESTAURANT)
SCENARIO = str(RESTAURANT.with_name("return_dish.al"))
COMMANDS = ["compile", "plan", "explain", "query", "schema", "lint", "run", "experiment", "lsp"]
WORDS = sorted({decl for info in app.registered_commands
                for parameter in inspect.signature(info.callback).parameters.values()
                for decl in (getattr(parameter.default, "param_decls", None) or ())}
               | {"0", "1", "7", "20", "1000", "1001", "-1", "2.5", "0.0", "01", "1e3", " 3", "text", "json",
                  "github", "cardinality", "subset", "Text", "x", "is_open(d2)", "-in_hand(rob1, ds1)", DOMAIN,
                  SCENARIO, str(RESTAURANT.parent), "nope.al", "", "--", "-", "--help", "--format=json", "-o",
                  "--all", "--no-all", "move", "mixed", "W2"})


def _typer_reads(arguments: list[str]) -> dict:
    command = get_command(app).commands[arguments[0]]
    return command.make_context(arguments[0], list(arguments[1:])).params


@pytest.mark.parametrize("arguments", [
    ["plan", DOMAIN, SCENARIO],
    ["plan", DOMAIN, SCENARIO, "--max-steps", "7", "--all", "--concurrent", "--cr-semantics", "subset",
     "--format", "json", "--time-limit", "2.5"],
    ["plan", "--format", "json", DOMAIN, "--max-steps", "0", SCENARIO],
    ["compile", DOMAIN], ["compile", DOMAIN, SCENARIO, "-o", "build/x"], ["compile", DOMAIN, "--output", "o"],
    ["explain", DOMAIN, SCENARIO, "--all"], ["query", DOMAIN, SCENARIO, "is_open(d2)", "--at", "1"],
    ["schema", DOMAIN, "--action", "move"], ["run", "build/x/x.json", "--seed", "3", "--policy", "asp"],
    ["lint", "domains"], ["lint", DOMAIN, SCENARIO, "--select", "W2", "--max-steps", "3", "--format", "github"],
])
def test_plain_command_lines_are_read_as_typer_reads_them(arguments):
    parsed = fastcli.parse(app, arguments)
    assert parsed is not None, arguments
    command, values = parsed
    assert command is next(c.callback for c in app.registered_commands if c.name == arguments[0])
    assert values == _typer_reads(arguments)


@pytest.mark.parametrize("arguments", [
    [], ["plan"], ["plan", DOMAIN], ["plan", DOMAIN, SCENARIO, "extra"], ["plan", DOMAIN, SCENARIO, "--help"],
    ["plan", DOMAIN, SCENARIO, "--max-steps=3"], ["plan", DOMAIN, SCENARIO, "--all", "--all"],
    ["plan", DOMAIN, SCENARIO, "--max-steps", "1001"], ["plan", DOMAIN, SCENARIO, "--format", "JSON"],
    ["plan", "nope.al", SCENARIO], ["plan", str(RESTAURANT.parent), SCENARIO],
    ["query", DOMAIN, SCENARIO, "--", "-in_hand(rob1, ds1)"], ["lint"], ["lint", "nope"], ["experiment"],
    ["experiment", DOMAIN, "--sweep", "threshold=0.5"], ["lsp"],
    ["nope"], ["--help"],
])
def test_anything_else_goes_to_typer(arguments):
    assert fastcli.parse(app, arguments) is None


POOLS = {int: ["0", "1", "7", "20", "1000", "1001", "01", "-1", "x"],
         float: ["0", "2.5", "0.0", "1e3", "-1", "5."], str: ["x", "move", "W2", "text", "-x", ""],
         Path: [DOMAIN, "build/o", "nope.al", str(RESTAURANT.parent), "", "-"]}


def _options(command: str) -> list[tuple[str, list[str] | None]]:
    """Each option of ``command`` with values to try (None for a flag)."""
    info = next(c for c in app.registered_commands if c.name == command)
    hints = typing.get_type_hints(info.callback)
    found = []
    for parameter in inspect.signature(info.callback).parameters.values():
        for decl in getattr(parameter.default, "param_decls", None) or ():
            if not decl.startswith("-"):
                continue
            kind = hints[parameter.name]
            if typing.get_origin(kind) is typing.Union:
                kind = next(a for a in typing.get_args(kind) if a is not type(None))
            if kind is bool:
                found.append((decl, None))
            elif isinstance(kind, type) and issubclass(kind, enum.Enum):
                found.append((decl, [m.value for m in kind] + ["JSON", "x"]))
            else:
                found.append((decl, POOLS.get(kind, ["x", "a,b"])))
    return found


@st.composite
def command_lines(draw):
    """A command, its files, and options with values good and bad, in any order."""
    command = draw(st.sampled_from(COMMANDS))
    pieces = [[word] for word in draw(st.sampled_from([[DOMAIN], [DOMAIN, SCENARIO],
                                                        [DOMAIN, SCENARIO, "is_open(d2)"], []]))]
    options = _options(command)
    for _ in range(draw(st.integers(0, 4)) if options else 0):
        decl, values = draw(st.sampled_from(options))
        pieces.append([decl] if values is None else [decl, draw(st.sampled_from(values))])
    if draw(st.integers(0, 4)) == 0:
        pieces.append([draw(st.sampled_from(WORDS))])
    order = draw(st.permutations(pieces))
    return [command] + [word for piece in order for word in piece]


@settings(max_examples=1000, deadline=None)
@given(command_lines())
def test_whatever_is_read_here_typer_reads_the_same(arguments):
    parsed = fastcli.parse(app, arguments)
    if parsed is not None:
        assert parsed[1] == _typer_reads(arguments), arguments


def test_alc_plan_imports_no_pydantic():
    done = subprocess.run([sys.executable, "-X", "importtime", "-m", "alc", "plan", DOMAIN, SCENARIO],
                          capture_output=True, text=True, cwd=ROOT, timeout=120)
    assert done.returncode == 0, done.stderr
    assert "plan of 5 steps" in done.stdout
    imported = {line.rsplit("|", 1)[-1].strip() for line in done.stderr.splitlines() if "|" in line}
    assert "alc.fastcli" in imported and not {m for m in imported if m.split(".")[0] in ("pydantic", "rich")}
