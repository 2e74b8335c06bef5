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

import sys
import tempfile
from pathlib import Path

from alc.explain import explain, history_session
from alc.pipeline import compile_files
from bench import harness
from bench.restaurant_gen import domain, walk

AREAS = 60


def main(argv: list[str] | None = None) -> int:
    parser = harness.options(__doc__.splitlines()[0])
    options = parser.parse_args(argv)
    lengths = [5, 10] if options.quick else [5, 10, 20, 30, 40, 50]
    repeat = options.repeat or (1 if options.quick else 3)
    rows = []
    with harness.reporting("bench_diagnosis", options) as out, tempfile.TemporaryDirectory() as folder:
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
            # The two sides in turns, so that the machine's load falls on both alike.
            times = harness.interleave({"explain": lambda: explain(compiled),
                                        "consistent": lambda: history_session(baseline)}, repeat)
            seconds, consistent = harness.median(times["explain"]), harness.median(times["consistent"])
            print(f"{steps:>5} {len(result.explanations):>12} {seconds:>10.3f} {consistent:>12.3f} "
                  f"{seconds / consistent:>6.1f}")
            rows.append({"steps": steps, "explanations": len(result.explanations), "explain": seconds,
                         "consistent": consistent})
        last = rows[-1]
        out.figure("diagnosis as the history grows (no target)", f"explain / consistency check at "
                   f"{last['steps']} steps", last["explain"] / last["consistent"], "x")
        out.details["rows"] = rows
    return 0


if __name__ == "__main__":
    sys.exit(main())
