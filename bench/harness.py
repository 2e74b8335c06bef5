"""The harness every benchmark in bench/ shares: its options, timing, repeats,
interleaving, medians, provenance and its JSON report.

A benchmark's ``main`` builds its options with ``options(description)`` (which
gives ``--quick``, ``--repeat`` and ``--json``), times with ``timed`` or, to
compare two sides, ``interleave``, and ends with a ``Report``: one ``figure`` per
target it is held to, and whatever else it found as ``details``. With ``--json``
the report is the only thing on stdout (what the benchmark prints as it goes is
sent to stderr); without it, the text is as before, then the figures.

``bench/run`` runs every benchmark with ``--json`` and prints the table of
docs/performance.md from their reports (``bench/table.py``).
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import platform
import statistics
import subprocess
import sys
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Callable, Iterator, Sequence

FORMAT = "alc-bench 1"


def options(description: str) -> argparse.ArgumentParser:
    """The options every benchmark takes; a benchmark adds its own to them."""
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("--quick", action="store_true", help="a small, short run (a smoke test, not a figure)")
    parser.add_argument("--repeat", type=int, help="runs of each measurement; the median is reported")
    parser.add_argument("--json", action="store_true", help="print the report as JSON, and nothing else, on stdout")
    return parser


def timed(function: Callable[[], Any]) -> tuple[Any, float, float]:
    """``function()``'s value, and the wall and process CPU seconds it took."""
    started, cpu = time.perf_counter(), time.process_time()
    value = function()
    return value, time.perf_counter() - started, time.process_time() - cpu


def repeat(function: Callable[[], Any], times: int, cpu: bool = False) -> list[float]:
    """The wall (or CPU) seconds of ``times`` calls of ``function``."""
    return [timed(function)[2 if cpu else 1] for _ in range(times)]


def interleave(sides: dict[str, Callable[[], Any]], times: int, cpu: bool = False) -> dict[str, list[float]]:
    """The seconds of each side, run in turns: each round runs every side once,
    each round in the other order (A B, B A, ...), so that a change in the
    machine's load falls on both sides alike."""
    names = list(sides)
    seconds: dict[str, list[float]] = {name: [] for name in names}
    for round_ in range(times):
        for name in (names if round_ % 2 == 0 else names[::-1]):
            seconds[name].append(timed(sides[name])[2 if cpu else 1])
    return seconds


def median(values: Sequence[float]) -> float:
    return statistics.median(values)


def load() -> list[float]:
    """The machine's load averages over 1, 5 and 15 minutes (empty where unknown)."""
    try:
        return [round(v, 2) for v in os.getloadavg()]
    except OSError:
        return []


def provenance(*libraries) -> dict:
    """What was measured, and where: alc's version and commit (and whether alc/ or
    grammar/ had local changes), Python's, the given libraries' versions, the
    machine, its cores and its load now."""
    import alc

    where = Path(alc.__file__).resolve().parent.parent
    try:
        commit = subprocess.run(["git", "-C", str(where), "rev-parse", "--short", "HEAD"],
                                capture_output=True, text=True, timeout=10).stdout.strip()
        dirty = bool(subprocess.run(["git", "-C", str(where), "status", "--porcelain", "alc", "grammar"],
                                    capture_output=True, text=True, timeout=10).stdout.strip())
    except (OSError, subprocess.SubprocessError):
        commit, dirty = "", False
    return {"alc": alc.__version__, "commit": commit or None, "local_changes": dirty, "path": str(where),
            "python": sys.version.split()[0],
            "libraries": {lib.__name__: getattr(lib, "__version__", "?") for lib in libraries},
            "machine": platform.machine(), "system": platform.system(), "cores": os.cpu_count(),
            "load": load()}


def describe(where: dict) -> str:
    """``provenance`` as one line of text."""
    state = (f"git {where['commit']}{' with local changes to alc/ or grammar/' if where['local_changes'] else ''}"
             if where["commit"] else "not a git checkout")
    versions = "".join(f", {name} {version}" for name, version in where["libraries"].items())
    loads = f", load average {where['load'][0]:.2f}" if where["load"] else ""
    return (f"alc {where['alc']} from {where['path']} ({state}); python {where['python']}{versions},"
            f" nproc {where['cores']}{loads}")


def alc_command() -> list[str]:
    """The command line that starts alc in a new process: the venv's `alc`
    script beside this Python, else `python -m alc`."""
    alc = Path(sys.executable).with_name("alc")
    return [str(alc)] if alc.exists() else [sys.executable, "-m", "alc"]


@dataclass
class Figure:
    """One figure a target is judged by: ``value`` in ``unit``, met when it is at
    most ``limit`` (None: a figure with no target of its own)."""

    target: str
    name: str
    value: float
    unit: str
    limit: float | None = None
    samples: list[float] = field(default_factory=list)

    @property
    def met(self) -> bool | None:
        return None if self.limit is None else self.value <= self.limit


@dataclass
class Report:
    """A benchmark's results: its figures, details, and where they were measured."""

    benchmark: str
    command: str
    quick: bool = False
    figures: list[Figure] = field(default_factory=list)
    details: dict = field(default_factory=dict)
    provenance: dict = field(default_factory=dict)

    def figure(self, target: str, name: str, value: float, unit: str = "s", limit: float | None = None,
               samples: Sequence[float] = ()) -> Figure:
        found = Figure(target, name, value, unit, limit, list(samples))
        self.figures.append(found)
        return found

    def to_json(self) -> dict:
        return {"format": FORMAT, "benchmark": self.benchmark, "command": self.command, "quick": self.quick,
                "provenance": self.provenance,
                "figures": [{**asdict(f), "met": f.met} for f in self.figures], "details": self.details}


@contextlib.contextmanager
def reporting(benchmark: str, args: argparse.Namespace, *libraries) -> Iterator[Report]:
    """The report of one run of a benchmark, printed at the end: as JSON alone on
    stdout with ``--json`` (what the benchmark prints meanwhile goes to stderr),
    else its figures as text after the benchmark's own output. The provenance
    is taken at the start (the machine's load then) and the load again at the end."""
    command = " ".join(["python -m bench." + benchmark] + sys.argv[1:])
    report = Report(benchmark, command, quick=bool(getattr(args, "quick", False)),
                    provenance=provenance(*libraries))
    stdout = sys.stdout
    redirect = contextlib.redirect_stdout(sys.stderr) if args.json else contextlib.nullcontext()
    with redirect:
        if not args.json:
            print(f"{benchmark}: {describe(report.provenance)}")
        yield report
    report.provenance["load_after"] = load()
    if args.json:
        stdout.write(json.dumps(report.to_json(), indent=2) + "\n")
        return
    for f in report.figures:
        verdict = "" if f.met is None else f"  target at most {f.limit:g} {f.unit}: {'met' if f.met else 'NOT met'}"
        print(f"figure: {f.target}: {f.name} = {f.value:.4g} {f.unit}{verdict}")
