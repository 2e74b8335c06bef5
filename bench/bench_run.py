"""Reasoning time and belief size per executed action of the mixed loop, as the
restaurant grows (issue: relevance should keep the per-action reasoning nearly
independent of the domain's size).

For each size, the restaurant of bench/bench_belief.py (``restaurant(n)``: n
areas, two to a room, a door between rooms, objects in proportion) with the task
of Example 1 (take ds1 from a1 to a3, through door d2: a 5-step plan), run by
the mixed agent against a noise-free simulated world. Per executed action it
reports the agent's reasoning (relevance and belief, the commit, the check that
the rest of the plan still reaches the goal), and apart from it the planning
time, and the largest belief in probabilities and bytes. Sizes whose run does
not finish within ``--budget`` seconds are reported as such.

    python -m bench.bench_run [--sizes 10 100 1000] [--budget 600] [--quick] [--json]
"""

from __future__ import annotations

import multiprocessing
import sys
import tempfile
import time
from pathlib import Path

from bench import harness
from bench.bench_belief import restaurant

TASK_GOAL = "goal\n  has_location(ds1, a3), -in_hand(rob1, ds1).\n"


def measure(n: int) -> dict:
    """One run of the task at ``n`` areas: per-action figures."""
    from alc import runtime
    from alc.pipeline import compile_files
    from alc.runtime.world import SimulatedWorld, WorldConfig

    with tempfile.TemporaryDirectory() as folder:
        folder = Path(folder)
        domain_text, scenario_text, _ = restaurant(n)
        # The robot has located nobody yet: left open, every person might be
        # seated at every table, persons x tables at every planned step.
        located = "".join(f"  -located(rob1, p{i}).\n" for i in range(1, max(1, n // 4) + 1))
        scenario_text = scenario_text.replace("initially\n", "initially\n" + located, 1)
        (folder / "restaurant.al").write_text(domain_text, encoding="utf-8")
        (folder / "task.al").write_text(scenario_text + TASK_GOAL, encoding="utf-8")
        started = time.perf_counter()
        compiled = compile_files(folder / "restaurant.al", folder / "task.al")
        (folder / "restaurant.lp").write_text(compiled.domain.text, encoding="utf-8")
        (folder / "task.lp").write_text(compiled.scenario.text, encoding="utf-8")
        (folder / "restaurant.json").write_text(compiled.manifest_text(), encoding="utf-8")
        compile_seconds = time.perf_counter() - started
        artifact = runtime.load(folder / "restaurant.json")
        world = SimulatedWorld(artifact, WorldConfig(), seed=1)
        agent = runtime.Agent(artifact)
        started = time.perf_counter()
        trace = runtime.run(agent, world, max_steps=20)
        wall = time.perf_counter() - started
    metrics = trace.metrics
    actions = max(1, metrics.actions)
    reasoning = metrics.belief_seconds + metrics.check_seconds
    return {"areas": n, "outcome": trace.outcome, "goal_in_world": trace.goal_in_world,
            "actions": metrics.actions, "compile_seconds": round(compile_seconds, 3),
            "reasoning_ms_per_action": round(1000 * reasoning / actions, 2),
            "relevance_and_belief_ms_per_action": round(1000 * metrics.belief_seconds / actions, 2),
            "check_ms_per_action": round(1000 * metrics.check_seconds / actions, 2),
            "planning_seconds": round(metrics.planning_seconds, 3),
            "largest_belief_probabilities": metrics.largest_belief,
            "largest_belief_bytes": metrics.largest_belief * 8, "run_seconds": round(wall, 3)}


def _measure_in(n: int, queue) -> None:
    try:
        queue.put(measure(n))
    except Exception as error:   # reported, not raised: the other sizes still run
        queue.put({"areas": n, "error": f"{type(error).__name__}: {error}"})


def bounded(n: int, budget: float) -> dict:
    """``measure(n)`` in a process of its own, given up after ``budget`` seconds."""
    queue = multiprocessing.get_context("fork").Queue()
    process = multiprocessing.get_context("fork").Process(target=_measure_in, args=(n, queue))
    process.start()
    process.join(budget)
    if process.is_alive():
        process.kill()
        process.join()
        return {"areas": n, "error": f"did not finish within {budget:g} s"}
    return queue.get() if not queue.empty() else {"areas": n, "error": "the measuring process died"}


def main(argv=None) -> int:
    parser = harness.options(__doc__.split("\n\n")[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=None, help="areas (default 10 100 1000)")
    parser.add_argument("--budget", type=float, default=600.0, help="seconds allowed for one size")
    options = parser.parse_args(argv)
    import clingo
    import numpy

    sizes = options.sizes or ([10] if options.quick else [10, 100, 1000])
    with harness.reporting("bench_run", options, clingo, numpy) as out:
        rows = [bounded(n, options.budget) for n in sizes]
        print("| areas | outcome | actions | reasoning ms/action | of it: relevance+belief | check | planning s "
              "| largest belief (probabilities, bytes) |")
        print("| --- | --- | --- | --- | --- | --- | --- | --- |")
        for row in rows:
            if "error" in row:
                print(f"| {row['areas']} | {row['error']} | | | | | | |")
                continue
            print(f"| {row['areas']} | {row['outcome']} | {row['actions']} | {row['reasoning_ms_per_action']} | "
                  f"{row['relevance_and_belief_ms_per_action']} | {row['check_ms_per_action']} | "
                  f"{row['planning_seconds']} | {row['largest_belief_probabilities']}, "
                  f"{row['largest_belief_bytes']} |")
        base = next((r for r in rows if "error" not in r), None)
        for row in rows:
            if base is not None and "error" not in row and row is not base:
                print(f"{row['areas']} areas / {base['areas']} areas, reasoning per action: "
                      f"{row['reasoning_ms_per_action'] / base['reasoning_ms_per_action']:.2f}x")
        if base is not None and base["areas"] == 10:
            out.figure("reasoning per action under 100 ms at 10 areas", "mixed agent, 10 areas",
                       base["reasoning_ms_per_action"] / 1000, "s", 0.1)
        largest = next((r for r in rows if r["areas"] == 1000), None)
        # Against the 10 areas measured in the same run only (not 1,000 against itself).
        if base is not None and base["areas"] == 10 and largest is not None:
            value = (largest["reasoning_ms_per_action"] / base["reasoning_ms_per_action"]
                     if "error" not in largest else float("inf"))
            out.figure("reasoning per action at 1,000 areas within 3x of 10 areas",
                       "1,000 areas / 10 areas", value, "x", 3.0)
        out.details["results"] = rows
    return 0


if __name__ == "__main__":
    sys.exit(main())
