"""Compile time of a large generated AL system description.

    python -m bench.bench_compile            # 1,000 and 10,000 laws, median of 3
    python -m bench.bench_compile --quick    # 100 and 300 laws, one run

For each size, bench/gen.py writes a domain of that many laws to a temporary
folder, and the benchmark times, in the same process, after building the Lark
parser and one untimed compile:

- the floor: reading the file and parsing it as ``alc.parse.parse`` does when it
  finds no error (alc's scan of the tokens, fed to Lark's LALR parser of
  grammar/al.lark, built once beforehand, whose callbacks build the AST as it
  parses), nothing else; and, for comparison, the same parse with Lark's own
  lexer (what alc did before, and does again where a file has a syntax error),
  Lark's parse of the grammar into Lark's own tree (no callbacks) and Lark's
  lexer alone;
- each stage alone: read, ``alc.parse.parse`` (the floor's parse and the Document;
  on a file with errors it would parse again with Lark's lexer), ``alc.check.check``,
  ``alc.lower.lower_domain``, ``alc.emit.render_domain``;
- the total: ``alc.pipeline.compile_files`` on the file, end to end, and the same
  with Python's garbage collector off;
- the manifest: ``Compiled.manifest()`` and its JSON text, which ``alc compile``
  writes beside the program (compile_files does not build it);
- the command: ``alc compile FILE -o DIR`` in a new process, interpreter start,
  program and manifest included: what a user waits for.

Wall and process CPU time are printed; each figure is the median of the runs. The
target is under 2 s for 10,000 laws, which the total and the command are each held
to; the ratios printed are total / target, command / target and total / floor.
"""

from __future__ import annotations

import gc
import statistics
import subprocess
import sys
import tempfile
import time
from functools import lru_cache
from pathlib import Path

import lark
from lark import Lark

from alc.check import check
from alc.diagnostics import Diagnostics
from alc.emit import render_domain
from alc.lower import lower_domain
from alc.parse import LARK_OPTIONS, _run_fast, collector_paused, grammar, parse, parser
from alc.pipeline import compile_files

from bench import harness
from bench.harness import alc_command
from bench.gen import domain

TARGET_SECONDS = 2.0
TARGET_LAWS = 10_000
STAGES = ("read", "parse", "check", "lower", "render")


def _timed(function, *args):
    """The value, the wall time and the process CPU time of one call."""
    gc.collect()
    started, cpu = time.perf_counter(), time.process_time()
    value = function(*args)
    return value, time.perf_counter() - started, time.process_time() - cpu


def _read(path: Path) -> str:
    return path.read_text(encoding="utf-8")


def floor_once(path: Path) -> tuple[float, float]:
    """Read the file and parse it into the AST as alc does where there is no
    error: the least any compile must do (wall, cpu)."""
    gc.collect()
    started, cpu = time.perf_counter(), time.process_time()
    if _run_fast(_read(path), str(path)) is None:
        raise SystemExit(f"{path}: alc's scan of the tokens gave up on the generated domain")
    return time.perf_counter() - started, time.process_time() - cpu


@lru_cache(maxsize=1)
def _tree_parser() -> Lark:
    """alc's grammar and Lark options, with no callbacks: Lark builds its own tree."""
    return Lark(grammar(), **LARK_OPTIONS)


def lark_lexed_once(path: Path) -> float:
    """The floor's parse with Lark's contextual lexer instead of alc's scan (wall)."""
    def lark_parse():
        with collector_paused():
            parser().parse(_read(path), start="start")
    return _timed(lark_parse)[1]


def below_floor_once(path: Path) -> tuple[float, float]:
    """Two figures beside the floor: Lark's lexer alone (the token stream), and
    Lark's parse into its own tree, which tells what alc's callbacks cost."""
    gc.collect()
    started = time.perf_counter()
    for _ in _tree_parser().lex(_read(path)):
        pass
    lex = time.perf_counter() - started
    gc.collect()
    started = time.perf_counter()
    _tree_parser().parse(_read(path), start="start")
    return lex, time.perf_counter() - started


def stages_once(path: Path, n_laws: int) -> dict[str, float]:
    diagnostics = Diagnostics()
    seconds = {}
    text, seconds["read"], seconds["read_cpu"] = _timed(_read, path)
    document, seconds["parse"], seconds["parse_cpu"] = _timed(parse, text, str(path), diagnostics)
    model, seconds["check"], seconds["check_cpu"] = _timed(check, document, None, diagnostics)
    lowered, seconds["lower"], seconds["lower_cpu"] = _timed(lower_domain, model)
    program, seconds["render"], seconds["render_cpu"] = _timed(render_domain, model, lowered)
    if diagnostics.has_errors:
        raise SystemExit(f"the generated domain has errors: {diagnostics.sorted()[:3]}")
    laws = len(model.statics) + len(model.constraints) + len(model.causal_laws) + len(model.impossibles)
    if laws != n_laws:
        raise SystemExit(f"the generated domain has {laws} laws, not {n_laws}")
    seconds["_lines"] = program.text.count("\n")
    return seconds


def total_once(path: Path) -> tuple[float, float]:
    """compile_files end to end (wall, cpu)."""
    gc.collect()
    started, cpu = time.perf_counter(), time.process_time()
    compile_files(path)
    return time.perf_counter() - started, time.process_time() - cpu


def total_without_gc_once(path: Path) -> tuple[float, float]:
    """compile_files with Python's cyclic garbage collector switched off (wall, cpu)."""
    gc.collect()
    gc.disable()
    try:
        started, cpu = time.perf_counter(), time.process_time()
        compile_files(path)
        return time.perf_counter() - started, time.process_time() - cpu
    finally:
        gc.enable()


def manifest_once(path: Path) -> tuple[float, float]:
    """The manifest of a compiled file and its JSON text, as `alc compile` writes it (wall, cpu)."""
    compiled = compile_files(path)
    gc.collect()
    started, cpu = time.perf_counter(), time.process_time()
    compiled.manifest_text()
    return time.perf_counter() - started, time.process_time() - cpu


def command_once(path: Path, out: Path) -> float:
    """`alc compile FILE -o DIR` in a new process (wall); it must succeed."""
    command = alc_command()
    started = time.perf_counter()
    done = subprocess.run(command + ["compile", str(path), "-o", str(out)], capture_output=True, text=True)
    seconds = time.perf_counter() - started
    if done.returncode != 0:
        raise SystemExit(f"alc compile failed: {done.stderr[:500]}")
    return seconds


def warm_up(folder: Path) -> None:
    """Build the Lark parser and load the templates once, outside every timing,
    and print what that costs (a one-time cost of each process)."""
    _, build, _ = _timed(parser)
    _tree_parser()
    path = folder / "warmup.al"
    path.write_text(domain(10), encoding="utf-8")
    _, first, _ = _timed(compile_files, path)
    _, second, _ = _timed(compile_files, path)
    print(f"one-time: Lark parser build {build:.3f} s; first compile of 10 laws {first:.3f} s, "
          f"second {second:.3f} s (template loading and other first-call costs: {first - second:.3f} s)")


def run(sizes: list[int], repeat: int) -> list[dict]:
    results = []
    with tempfile.TemporaryDirectory(prefix="alc-bench-") as folder:
        warm_up(Path(folder))
        for n_laws in sizes:
            path = Path(folder) / f"generated{n_laws}.al"
            path.write_text(domain(n_laws), encoding="utf-8")
            floors, stage_runs, totals, below, no_gc, manifests, commands = [], [], [], [], [], [], []
            for _ in range(repeat):
                commands.append(command_once(path, Path(folder) / "out"))
                manifests.append(manifest_once(path))
                floors.append(floor_once(path))
                below.append(below_floor_once(path) + (lark_lexed_once(path),))
                stage_runs.append(stages_once(path, n_laws))
                totals.append(total_once(path))
                no_gc.append(total_without_gc_once(path))
            row = {
                "laws": n_laws,
                "bytes": path.stat().st_size,
                "asp_lines": stage_runs[0]["_lines"],
                "floor": statistics.median(f[0] for f in floors),
                "floor_cpu": statistics.median(f[1] for f in floors),
                "total": statistics.median(t[0] for t in totals),
                "total_cpu": statistics.median(t[1] for t in totals),
                "total_no_gc": statistics.median(n[0] for n in no_gc),
                "total_no_gc_cpu": statistics.median(n[1] for n in no_gc),
                "lex": statistics.median(b[0] for b in below),
                "lark_tree": statistics.median(b[1] for b in below),
                "lark_lexed": statistics.median(b[2] for b in below),
                "manifest": statistics.median(m[0] for m in manifests),
                "manifest_cpu": statistics.median(m[1] for m in manifests),
                "command": statistics.median(commands),
                "commands": commands,
                "runs": repeat,
            }
            for stage in STAGES:
                row[stage] = statistics.median(r[stage] for r in stage_runs)
                row[stage + "_cpu"] = statistics.median(r[stage + "_cpu"] for r in stage_runs)
            row["stages_sum"] = sum(row[s] for s in STAGES)
            row["stages_sum_cpu"] = sum(row[s + "_cpu"] for s in STAGES)
            results.append(row)
            report(row)
    return results


def report(row: dict) -> None:
    print(f"laws={row['laws']}  source={row['bytes']} bytes  output={row['asp_lines']} ASP lines"
          f"  (median of {row['runs']})")
    for stage in STAGES:
        print(f"  {stage:<8} {row[stage]:9.3f} s   (cpu {row[stage + '_cpu']:.3f} s)")
    print(f"  {'sum':<8} {row['stages_sum']:9.3f} s   (cpu {row['stages_sum_cpu']:.3f} s; the stages timed one by one)")
    print(f"  total    {row['total']:9.3f} s   (compile_files, end to end; cpu {row['total_cpu']:.3f} s)")
    print(f"  floor    {row['floor']:9.3f} s   (read + alc's scan and Lark's parser into the AST only;"
          f" cpu {row['floor_cpu']:.3f} s)")
    print(f"  total/floor = {row['total'] / row['floor']:.2f}x wall, {row['total_cpu'] / row['floor_cpu']:.2f}x cpu")
    print(f"  for comparison: total with the garbage collector off {row['total_no_gc']:.3f} s"
          f" (cpu {row['total_no_gc_cpu']:.3f} s);"
          f" the floor's parse with Lark's lexer {row['lark_lexed']:.3f} s;"
          f" Lark parse into Lark's tree, no callbacks {row['lark_tree']:.3f} s;"
          f" Lark lexer alone {row['lex']:.3f} s")
    print(f"  manifest {row['manifest']:9.3f} s   (Compiled.manifest() and its JSON; cpu {row['manifest_cpu']:.3f} s)")
    print(f"  command  {row['command']:9.3f} s   (alc compile FILE -o DIR, new process; runs: "
          f"{', '.join(f'{c:.2f}' for c in row['commands'])})")
    if row["laws"] == TARGET_LAWS:
        for key, label in (("total", "total"), ("command", "command")):
            verdict = "met" if row[key] < TARGET_SECONDS else "NOT met"
            print(f"  {label}/target = {row[key] / TARGET_SECONDS:.2f}x wall"
                  f"  (target: under {TARGET_SECONDS:g} s for {TARGET_LAWS} laws): {verdict}")
    else:
        print(f"  (the target, under {TARGET_SECONDS:g} s, is for {TARGET_LAWS} laws)")
    sys.stdout.flush()


def scaling(results: list[dict]) -> None:
    if len(results) < 2:
        return
    small, large = results[0], results[-1]
    factor = large["laws"] / small["laws"]
    print(f"scaling {small['laws']} -> {large['laws']} laws ({factor:g}x the laws):")
    for key in (*STAGES, "total", "floor", "manifest"):
        if small[key] > 0 and small[key + "_cpu"] > 0:
            print(f"  {key:<8} {large[key] / small[key]:8.1f}x wall, {large[key + '_cpu'] / small[key + '_cpu']:.1f}x cpu")


def main(argv: list[str] | None = None) -> int:
    options = harness.options(__doc__.split("\n\n")[0])
    options.add_argument("--sizes", type=int, nargs="+", help="law counts (default 1000 10000)")
    args = options.parse_args(argv)
    sizes = args.sizes or ([100, 300] if args.quick else [1_000, TARGET_LAWS])
    repeat = args.repeat or (1 if args.quick else 3)
    with harness.reporting("bench_compile", args, lark) as out:
        print(f"sizes {sizes}, {repeat} run(s) each")
        results = run(sizes, repeat)
        scaling(results)
        largest = results[-1]
        limit = TARGET_SECONDS if largest["laws"] == TARGET_LAWS else None
        target = f"compile {TARGET_LAWS:,} laws in under {TARGET_SECONDS:g} s"
        out.figure(target, f"compile_files, {largest['laws']:,} laws", largest["total"], "s", limit)
        out.figure(target, f"alc compile (new process), {largest['laws']:,} laws", largest["command"], "s", limit,
                   samples=largest["commands"])
        out.details["sizes"] = results
    return 0


if __name__ == "__main__":
    sys.exit(main())
