"""Lint time: the shipped domains, a generated domain of 10,000 laws, and the
re-check of one edited file as the language server asks for it.

    python -m bench.bench_lint              # 10,000 laws, medians of 3
    python -m bench.bench_lint --quick      # 1,000 laws, one run
    python -m bench.bench_lint --laws 3000  # another size

Figures:

- CLI: the wall time of `alc lint` in a new process (interpreter start and
  imports included), on domains/ and on the generated file (bench/gen.py);
- in process, the generated file by stage: parse, check, the syntactic rules
  (W1, W2), and the clingo probe (W201's confirmation, W3, W401-W403: cutting
  the domain into parts, then the lowering and rendering, grounding and solves
  of the parts, each summed over the parts, which run in worker processes where
  there are cores, and the probe's wall time, "probe: in all", as
  ``alc.lint.states.probe`` times them);
- the CLI's time against the parse's in the same run (the least any lint
  does, which moves with the machine's speed as the CLI does);
- the server's re-check: ``alc.lint.lint_source`` on the text of one file with one
  law changed, with and without the rules that run clingo (``semantic``), for
  restaurant.al (linted with the 7 scenarios beside it), one scenario of it
  (planned, as W501 does), and the generated domain.

Targets: under 3 s on the CLI for 10,000 laws; under 300 ms for a re-check.
"""

from __future__ import annotations

import gc
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from alc.check import check
from alc.diagnostics import Diagnostics
from alc.lint import lint_paths, lint_source
from alc.lint.project import parse_text
from alc.lint.shape import check_singletons, conflicts
from alc.lint.states import contexts, probe
from alc.lint.usage import check_declarations

from bench import harness
from bench.harness import alc_command
from bench.gen import domain

ROOT = Path(__file__).resolve().parent.parent
DOMAINS = ROOT / "domains"
RESTAURANT = DOMAINS / "restaurant" / "restaurant.al"
SCENARIO = DOMAINS / "restaurant" / "return_dish.al"
CLI_TARGET, SERVER_TARGET = 3.0, 0.300


def _timed(function, *args, **kwargs):
    gc.collect()
    started = time.perf_counter()
    value = function(*args, **kwargs)
    return value, time.perf_counter() - started


def cli_seconds(*paths) -> float:
    command = alc_command()
    started = time.perf_counter()
    subprocess.run(command + ["lint", *map(str, paths)], capture_output=True, check=False)
    return time.perf_counter() - started


def stages(path: Path) -> dict[str, float]:
    """The generated file, stage by stage, in this process."""
    seconds = {}
    text = path.read_text(encoding="utf-8")
    from alc.lint.project import _parse
    _parse.cache_clear()
    source, seconds["parse"] = _timed(parse_text, text, str(path))
    diagnostics = Diagnostics()
    model, seconds["check"] = _timed(check, source.document, None, diagnostics)
    started = time.perf_counter()
    check_declarations(model, [], diagnostics)
    check_singletons(source.document, model.signature, diagnostics)
    found = conflicts(model)
    seconds["W1 + W2 (syntactic)"] = time.perf_counter() - started
    (context,) = contexts(source.document, model, [])
    gc.collect()
    probe(context, found, timing=seconds)
    seconds["total in process"] = _timed(lint_paths, [path])[1]
    return seconds


def edit(text: str, n: int) -> str:
    """The text with its last causal law changed in place (a comment after it),
    differently each time, so that nothing is cached from the previous run."""
    index = text.rindex(" causes ")
    end = text.index("\n", index)
    return text[:end] + f"  % edited {n}" + text[end:]


def recheck(path: Path, semantic: bool, repeat: int, domain_path: Path | None = None) -> float:
    text = path.read_text(encoding="utf-8")
    runs = []
    for n in range(repeat):
        edited = edit(text, n) if " causes " in text else text + f"% edited {n}\n"
        runs.append(_timed(lint_source, edited, str(path), None,
                           str(domain_path) if domain_path else None, None, semantic)[1])
    return statistics.median(runs)


def main(argv: list[str] | None = None) -> int:
    parser = harness.options(__doc__.splitlines()[0])
    parser.add_argument("--laws", type=int, default=None)
    args = parser.parse_args(argv)
    laws = args.laws or (1_000 if args.quick else 10_000)
    repeat = args.repeat or (1 if args.quick else 3)
    at_target = laws == 10_000
    with harness.reporting("bench_lint", args) as out, \
            tempfile.TemporaryDirectory(prefix="alc-bench-lint-") as folder:
        big = Path(folder) / "generated.al"
        big.write_text(domain(laws), encoding="utf-8")
        lint_paths([DOMAINS])  # warm the caches of this process for the in-process rows
        shipped_runs = [cli_seconds(DOMAINS) for _ in range(repeat)]
        shipped = statistics.median(shipped_runs)
        found = lint_paths([DOMAINS])
        print(f"alc lint domains/ (CLI, new process): {shipped:.2f} s, {len(found)} diagnostic(s)"
              f" [target {CLI_TARGET:.0f} s: {shipped / CLI_TARGET:.2f}]")
        runs = [cli_seconds(big) for _ in range(repeat)]
        generated = statistics.median(runs)
        print(f"alc lint of {laws:,} generated laws (CLI, new process): {generated:.2f} s"
              f" (runs: {', '.join(f'{r:.2f}' for r in runs)})"
              f" [target {CLI_TARGET:.0f} s: {generated / CLI_TARGET:.2f}]")
        cli = f"alc lint of 10,000 laws in under {CLI_TARGET:g} s"
        out.figure(cli, f"alc lint, {laws:,} generated laws", generated, "s",
                   CLI_TARGET if at_target else None, runs)
        out.figure(cli, "alc lint domains/", shipped, "s", None, shipped_runs)
        print(f"in process, {laws:,} laws, by stage:")
        by_stage = stages(big)
        for name, value in by_stage.items():
            print(f"  {name:<38} {value:7.3f} s")
        # The parse is the least any lint does, and moves with the machine's speed:
        # the CLI against it is a figure that runs at other moments can compare.
        print(f"  CLI / parse in this run: {generated / by_stage['parse']:.2f}x")
        out.details["stages"] = by_stage
        print("re-check of one edited file (lint_source), median of", repeat)
        server = f"lint's re-check of one edited file in under {SERVER_TARGET * 1000:.0f} ms"
        for label, path, domain_path in (("restaurant.al", RESTAURANT, None),
                                         ("return_dish.al", SCENARIO, RESTAURANT),
                                         (f"generated, {laws:,} laws", big, None)):
            for semantic in (False, True):
                value = recheck(path, semantic, repeat, domain_path)
                print(f"  {label:<24} semantic={str(semantic):<5} {value * 1000:8.0f} ms"
                      f" [target {SERVER_TARGET * 1000:.0f} ms: {value / SERVER_TARGET:.2f}]")
                out.figure(server, f"{label}, semantic={semantic}", value, "s", SERVER_TARGET)
    return 0


if __name__ == "__main__":
    sys.exit(main())
