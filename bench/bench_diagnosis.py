"""Diagnosis time on the restaurant scaled up, as the history grows.

The robot walks down a building of 60 areas (12 rooms, 11 doors), opening each
door it meets; at the end it finds the first door it opened closed again. The
minimal explanations are a lock of that door at any step after it was seen open,
so their number grows with the history too. For each history length the
benchmark compiles domain and scenario once, then times `explain` (the consistency
check that fails, then the minimal diagnosis); the baseline, in the same run, is
the consistency check of the same history without its final surprise.

    python -m bench.bench_diagnosis [--quick]
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
import time
from pathlib import Path

from alc.explain import explain, history_session
from alc.pipeline import compile_files
from bench.restaurant_gen import domain, walk

AREAS = 60


def _timed(function, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        started = time.perf_counter()
        function()
        times.append(time.perf_counter() - started)
    return statistics.median(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="two short histories, one run each")
    options = parser.parse_args()
    lengths = [5, 10] if options.quick else [5, 10, 20, 30, 40, 50]
    repeat = 1 if options.quick else 3
    with tempfile.TemporaryDirectory() as folder:
        root = Path(folder)
        (root / "building.al").write_text(domain(AREAS), encoding="utf-8")
        print(f"restaurant scaled to {AREAS} areas; median of {repeat} run(s)")
        print(f"{'steps':>5} {'explanations':>12} {'explain s':>10} {'consistent s':>12} {'ratio':>6}")
        for steps in lengths:
            history = walk(AREAS, steps)
            (root / "walk.al").write_text(history, encoding="utf-8")
            calm = "\n".join(history.splitlines()[:-1]) + "\n"
            (root / "calm.al").write_text(calm, encoding="utf-8")
            compiled = compile_files(root / "building.al", root / "walk.al")
            baseline = compile_files(root / "building.al", root / "calm.al")
            result = explain(compiled)
            assert result.status == "explained", result.status
            assert all(len(e.exogenous) == 1 for e in result.explanations)
            seconds = _timed(lambda: explain(compiled), repeat)
            consistent = _timed(lambda: history_session(baseline), repeat)
            print(f"{steps:>5} {len(result.explanations):>12} {seconds:>10.3f} {consistent:>12.3f} "
                  f"{seconds / consistent:>6.1f}")


if __name__ == "__main__":
    main()
