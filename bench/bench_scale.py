"""Planning as the restaurant grows (issue 19, "restaurant scale").

The shipped restaurant's laws over a generated building (bench/restaurant_gen.py:
areas a1..aN in a line, five to a room, a door between rooms, N/5 tables and
dishes, N/10 people), with a 5-step delivery: the robot stands at a4 holding ds1
and is to leave it at a6, behind the closed door d1 (move a5, move d1, open d1,
move a6, put down). The initial state is complete: every other thing stands at
an area of its own (thing k at area 7k mod N + 1), every door is closed and
unlocked, and the robot has located nobody. For each size it reports the CPU
seconds of compiling, and of ``plan_scenario`` (what `alc plan` runs) split into
grounding and solving, the median of ``--repeat`` runs, and the growth between
sizes as an exponent (seconds ~ N^k).

    python -m bench.bench_scale [--sizes 10 100 1000] [--repeat 3] [--json] [--quick]

Target: 1,000 areas in under 5 s.
"""

from __future__ import annotations

import math
import tempfile
from pathlib import Path

from alc.experiment.maps import ROOM, places
from bench import harness, restaurant_gen

SIZES = [10, 30, 100, 300, 1000]
PLAN = ["move(rob1,a5)", "move(rob1,d1)", "open(rob1,d1)", "move(rob1,a6)", "putdown(rob1,ds1)"]


def scenario(areas: int) -> str:
    """The delivery task at ``areas`` areas (see the module's docstring)."""
    things = max(1, areas // ROOM)
    others = [f"t{i}" for i in range(1, things + 1)] + [f"ds{i}" for i in range(2, things + 1)]
    others += [f"p{i}" for i in range(1, max(1, areas // 10) + 1)] + ["c1"]
    lines = ["initially", "  has_location(rob1, a4).", "  in_hand(rob1, ds1)."]
    lines += [f"  has_location({name}, a{7 * k % areas + 1})." for k, name in enumerate(others, start=1)]
    doors = [place for place in places(areas) if place.startswith("d")]
    lines += [f"  -is_open({d}).\n  -locked({d})." for d in doors]
    lines += [f"  -located(rob1, p{i})." for i in range(1, max(1, areas // 10) + 1)]
    lines += ["goal", "  has_location(ds1, a6), -in_hand(rob1, ds1)."]
    return "\n".join(lines) + "\n"


def measure(areas: int, repeat: int) -> dict:
    """Compile and plan the task at ``areas`` areas: CPU seconds, medians."""
    from alc.explain import plan_scenario
    from alc.pipeline import compile_files

    with tempfile.TemporaryDirectory() as folder:
        here = Path(folder)
        (here / "restaurant.al").write_text(restaurant_gen.domain(areas), encoding="utf-8")
        (here / "delivery.al").write_text(scenario(areas), encoding="utf-8")
        compiled, _, compile_cpu = harness.timed(lambda: compile_files(here / "restaurant.al", here / "delivery.al"))
        runs = []
        for _ in range(repeat):
            result, _, cpu = harness.timed(lambda: plan_scenario(compiled, 10))
            runs.append((cpu, result))
    cpu, result = sorted(runs, key=lambda run: run[0])[len(runs) // 2]
    actions = [a for step in result.plans[0] for a in step.actions] if result.status == "found" else []
    return {"areas": areas, "status": result.status, "length": result.length, "plan_is_expected": actions == PLAN,
            "compile_cpu_seconds": round(compile_cpu, 3), "plan_cpu_seconds": round(cpu, 3),
            "ground_seconds": round(result.timing.ground_seconds, 3),
            "solve_seconds": round(result.timing.solve_seconds, 3),
            "plan_cpu_samples": [round(c, 3) for c, _ in runs]}


def main(argv=None) -> None:
    parser = harness.options(__doc__.split("\n\n")[0])
    parser.add_argument("--sizes", type=int, nargs="+", help=f"numbers of areas (default {SIZES})")
    options = parser.parse_args(argv)
    sizes = options.sizes or ([10, 30] if options.quick else SIZES)
    repeat = options.repeat or (1 if options.quick else 3)
    import clingo

    with harness.reporting("bench_scale", options, clingo) as report:
        rows = []
        print("| areas | plan | compile, CPU s | plan, CPU s | of it grounding, s | solving, s |")
        print("| ---: | --- | ---: | ---: | ---: | ---: |")
        for areas in sizes:
            row = measure(areas, repeat)
            rows.append(row)
            shown = f"{row['length']} steps" if row["status"] == "found" else row["status"]
            if row["status"] == "found" and not row["plan_is_expected"]:
                shown += " (not the expected plan)"
            print(f"| {areas:,} | {shown} | {row['compile_cpu_seconds']} | {row['plan_cpu_seconds']} "
                  f"| {row['ground_seconds']} | {row['solve_seconds']} |", flush=True)
        for low, high in zip(rows, rows[1:]):
            if low["plan_cpu_seconds"] > 0:
                exponent = math.log(high["plan_cpu_seconds"] / low["plan_cpu_seconds"]) / math.log(
                    high["areas"] / low["areas"])
                print(f"{low['areas']} to {high['areas']} areas: planning grows as N^{exponent:.2f}")
        report.details["sizes"] = rows
        largest = rows[-1]
        report.figure("restaurant scale", f"5-step delivery at {largest['areas']:,} areas, plan CPU",
                      largest["plan_cpu_seconds"], "s", 5.0 if largest["areas"] == 1000 else None,
                      largest["plan_cpu_samples"])


if __name__ == "__main__":
    main()
