"""What starting `alc` costs: reading a command line imports no part of alc that
the command does not run, and `alc --help` (alc/usage.py) prints what typer
prints without importing typer."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest
from typer.testing import CliRunner

from alc import usage
from alc.cli import app
from helpers import ROOT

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
    result = json.loads(done.stdout)
    assert result["rounds"] == 3 and "load average" in result["provenance"]
    for name in ("floor", "clingo", "help", "plan"):
        entry = result["commands"][name]
        assert 0 < entry["wall"]["min"] <= entry["wall"]["median"] <= entry["wall"]["max"]
        assert entry["cpu"]["median"] > 0
    for name in ("help", "plan"):
        assert result["commands"][name]["cpu_paired_ratio"] > 0
