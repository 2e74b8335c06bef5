"""Start-up of the `alc` command, as whole processes, against `python -c "import clingo"`.

    python -m bench.bench_startup                  # 21 interleaved rounds (--repeat N)
    python -m bench.bench_startup --instructions   # and each process's instruction count
    python -m bench.bench_startup --quick --json   # 3 rounds, the report as JSON
    python -m bench.bench_startup --against ../base  # and the alc of another checkout

Each round starts, one after another and in an order that rotates from round to
round, a new process for each of:

- floor: `python -c pass`, the interpreter alone (with the venv's site, as every
  process here has);
- clingo: `python -c "import clingo"`, the reference of issue 19's targets;
- help: `alc --help`;
- plan: `alc plan` on Example 1 (domains/restaurant: restaurant.al, return_dish.al).

Wall time is taken around each process, CPU time (user + system) from the
kernel's account of the finished child. Each figure is the median over the
rounds, with the spread (lowest and highest); the ratios are each median over
the clingo process's median, and the median of the ratios paired within rounds.
On a machine shared with other work the paired ratios move least; the
instruction counts (``--instructions``: one run of each under
``valgrind --tool=callgrind``, which counts the instructions the process
executes whatever else runs) do not move at all.

Every process runs from cached bytecode and alc from its kept parser tables, as
an installed alc does: the benchmark gives them a private ``PYTHONPYCACHEPREFIX``
(and lifts ``PYTHONDONTWRITEBYTECODE``) and a private ``XDG_CACHE_HOME``, and
starts each once, untimed, to fill them; ``--as-is`` keeps the environment as it
is instead. The targets (issue 19):
plan within 1.6x of clingo, help within 1.3x.
"""

from __future__ import annotations

import os
import re
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from bench import harness
from bench.harness import alc_command

ROOT = Path(__file__).resolve().parent.parent
RESTAURANT = ROOT / "domains" / "restaurant"
REFERENCE = "clingo"
TARGETS = {"help": 1.3, "plan": 1.6}
NAMES = {"help": "`alc --help`", "plan": "`alc plan` on Example 1"}


def commands(against: Path | None = None) -> dict[str, tuple[list[str], dict[str, str]]]:
    """The processes timed, by name, each with what it adds to the environment.
    With ``against`` (another checkout of alc, e.g. a git worktree of main), alc
    runs as `python -m alc` from this checkout and from that one (help@base,
    plan@base), both first on PYTHONPATH."""
    alc, here = alc_command(), {}
    if against is not None:
        alc, here = [sys.executable, "-m", "alc"], {"PYTHONPATH": str(ROOT)}
    plan = ["plan", str(RESTAURANT / "restaurant.al"), str(RESTAURANT / "return_dish.al")]
    named = {
        "floor": ([sys.executable, "-c", "pass"], {}),
        REFERENCE: ([sys.executable, "-c", "import clingo"], {}),
        "help": ([*alc, "--help"], here),
        "plan": ([*alc, *plan], here),
    }
    if against is not None:
        there = {"PYTHONPATH": str(against)}
        named["help@base"] = ([*alc, "--help"], there)
        named["plan@base"] = ([*alc, *plan], there)
    return named


def environment(as_is: bool, cache: str) -> dict[str, str]:
    """The processes' environment: unless ``as_is``, a bytecode cache and an
    XDG cache (where alc keeps its parser tables) of their own, so that another
    alc on the machine, with another grammar, does not rewrite the tables between
    two runs (a rebuild cost about 540M instructions, a third of `alc plan` then)."""
    env = dict(os.environ)
    if not as_is:
        env.pop("PYTHONDONTWRITEBYTECODE", None)
        env["PYTHONPYCACHEPREFIX"] = os.path.join(cache, "bytecode")
        env["XDG_CACHE_HOME"] = os.path.join(cache, "xdg")
    return env


def run_once(command: list[str], env: dict[str, str]) -> tuple[float, float]:
    """Wall and CPU seconds of one process, started in the checkout its
    PYTHONPATH names (`python -m` puts that folder first); it must exit 0."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    started = time.perf_counter()
    done = subprocess.run(command, env=env, cwd=env.get("PYTHONPATH", ROOT), stdout=subprocess.DEVNULL,
                          stderr=subprocess.PIPE)
    wall = time.perf_counter() - started
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if done.returncode != 0:
        sys.exit(f"{' '.join(command)} exited {done.returncode}:\n{done.stderr.decode(errors='replace')}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu


def instructions(command: list[str], env: dict[str, str]) -> int | None:
    """The instructions one run of ``command`` executes (callgrind's Ir), or None
    without valgrind."""
    valgrind = shutil.which("valgrind")
    if valgrind is None:
        return None
    done = subprocess.run([valgrind, "--tool=callgrind", "--callgrind-out-file=/dev/null", *command],
                          env=env, cwd=env.get("PYTHONPATH", ROOT), stdout=subprocess.DEVNULL,
                          stderr=subprocess.PIPE, text=True)
    found = re.search(r"Collected : (\d+)", done.stderr)
    if done.returncode != 0 or found is None:
        sys.exit(f"valgrind {' '.join(command)} exited {done.returncode}:\n{done.stderr}")
    return int(found.group(1))


def summary(values: list[float]) -> dict[str, float]:
    return {"median": statistics.median(values), "min": min(values), "max": max(values)}


def measure(rounds: int, base_env: dict[str, str], count_instructions: bool, against: Path | None) -> dict:
    named = commands(against)
    names = list(named)
    envs = {name: dict(base_env, **extra) for name, (_, extra) in named.items()}
    for name, (command, _) in named.items():   # fills the bytecode cache, warms the file cache
        run_once(command, envs[name])
    walls: dict[str, list[float]] = {name: [] for name in names}
    cpus: dict[str, list[float]] = {name: [] for name in names}
    loads = [os.getloadavg()[0]]
    for number in range(rounds):
        shift = number % len(names)
        for name in names[shift:] + names[:shift]:
            wall, cpu = run_once(named[name][0], envs[name])
            walls[name].append(wall)
            cpus[name].append(cpu)
        loads.append(os.getloadavg()[0])
    result: dict = {"rounds": rounds, "load_average": summary(loads), "commands": {}}
    for name in names:
        entry = {"argv": named[name][0], "environment": named[name][1], "wall": summary(walls[name]), "cpu": summary(cpus[name])}
        if name != REFERENCE:
            for kind, series in (("wall", walls), ("cpu", cpus)):
                entry[f"{kind}_ratio"] = entry[kind]["median"] / statistics.median(series[REFERENCE])
                entry[f"{kind}_paired_ratio"] = statistics.median(
                    a / b for a, b in zip(series[name], series[REFERENCE]))
        result["commands"][name] = entry
    if count_instructions:
        counts = {name: instructions(named[name][0], envs[name]) for name in names}
        for name in names:
            result["commands"][name]["instructions"] = counts[name]
            if counts[name] is not None and counts[REFERENCE] and name != REFERENCE:
                result["commands"][name]["instructions_ratio"] = counts[name] / counts[REFERENCE]
    return result


def report(result: dict) -> str:
    lines = [f"{result['rounds']} interleaved rounds; load average {result['load_average']['median']:.2f} "
             f"(from {result['load_average']['min']:.2f} to {result['load_average']['max']:.2f})",
             f"{'':9} {'wall ms':>8} {'(min':>6} {'max)':>6} {'cpu ms':>8} {'(min':>6} {'max)':>6}"
             f" {'wall x':>7} {'paired':>7} {'cpu x':>6} {'paired':>7} {'instructions':>15} {'x':>6}"]
    for name, entry in result["commands"].items():
        wall, cpu = entry["wall"], entry["cpu"]
        row = (f"{name:9} {wall['median'] * 1e3:8.1f} {wall['min'] * 1e3:6.0f} {wall['max'] * 1e3:6.0f}"
               f" {cpu['median'] * 1e3:8.1f} {cpu['min'] * 1e3:6.0f} {cpu['max'] * 1e3:6.0f}")
        if name == REFERENCE:
            row += f" {'1.00':>7} {'':>7} {'1.00':>6} {'':>7}"
        else:
            row += (f" {entry['wall_ratio']:7.2f} {entry['wall_paired_ratio']:7.2f}"
                    f" {entry['cpu_ratio']:6.2f} {entry['cpu_paired_ratio']:7.2f}")
        if entry.get("instructions") is not None:
            ratio = entry.get("instructions_ratio", 1.0)
            row += f" {entry['instructions']:15,} {ratio:6.2f}"
        lines.append(row.rstrip())
    for name, target in TARGETS.items():
        entry = result["commands"][name]
        figures = [("wall", entry["wall_paired_ratio"]), ("cpu", entry["cpu_paired_ratio"])]
        if "instructions_ratio" in entry:
            figures.append(("instructions", entry["instructions_ratio"]))
        verdicts = ", ".join(f"{kind} {ratio:.2f}x {'met' if ratio <= target else 'not met'}"
                             for kind, ratio in figures)
        lines.append(f"target {name} within {target}x of {REFERENCE}: {verdicts}")
    return "\n".join(lines)


def main(argv=None) -> int:
    parser = harness.options(__doc__.splitlines()[0])
    parser.add_argument("--instructions", action="store_true",
                        help="also count each process's instructions under valgrind (callgrind)")
    parser.add_argument("--as-is", action="store_true",
                        help="the environment as it is (no private bytecode and parser-table caches)")
    parser.add_argument("--against", type=Path, metavar="DIR",
                        help="also time the alc of another checkout (help@base, plan@base)")
    args = parser.parse_args(argv)
    import clingo

    rounds = 3 if args.quick else args.repeat or 21
    with harness.reporting("bench_startup", args, clingo) as out:
        with tempfile.TemporaryDirectory(prefix="alc-bench-startup-") as cache:
            result = measure(rounds, environment(args.as_is, cache), args.instructions, args.against)
        result["caches"] = ("as the environment has them" if args.as_is else
                            "private, filled before timing (PYTHONPYCACHEPREFIX, XDG_CACHE_HOME)")
        print(f"bytecode and parser tables: {result['caches']}")
        print(report(result))
        for name, limit in TARGETS.items():
            entry = result["commands"][name]
            target = f"{NAMES[name]} within {limit}x of `python -c \"import clingo\"`"
            out.figure(target, "CPU time, paired ratio", entry["cpu_paired_ratio"], "x", limit,
                       samples=[entry["cpu"]["median"]])
            out.figure(target, "wall time, paired ratio", entry["wall_paired_ratio"], "x", limit)
            if "instructions_ratio" in entry:
                out.figure(target, "instructions, ratio", entry["instructions_ratio"], "x", limit)
        out.details.update(result)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
