"""How long the simulated world takes: building it, and one transition.

    python -m bench.bench_world            # the shipped restaurant; restaurant_gen at 10 and 100 areas
    python -m bench.bench_world --quick    # the shipped restaurant and 10 areas
    python -m bench.bench_world --json     # the report as JSON, with provenance (bench/harness.py)

For each domain, a world with no motion errors is built (parsing the programs and
the initial state: ``build``), then the actions of a plan are executed and timed
one by one: the first grounds the transition program (``first``), the others only
solve (``later``, their median). Each figure is the median over the repeats, each
repeat a new world.
"""

from __future__ import annotations

import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from types import MappingProxyType

from bench import harness, restaurant_gen
from bench.harness import alc_command

ROOT = Path(__file__).resolve().parent.parent
RESTAURANT = ROOT / "domains" / "restaurant"
SHIPPED_PLAN = ["move(rob1,a2)", "move(rob1,d2)", "open(rob1,d2)", "move(rob1,a3)", "putdown(rob1,ds1)"]
WALK = ["move(rob1,a4)", "move(rob1,a5)", "move(rob1,d1)", "open(rob1,d1)", "move(rob1,a6)",
        "move(rob1,a7)", "putdown(rob1,ds1)"]


def _compile(domain: Path, scenario: Path, folder: Path) -> Path:
    subprocess.run(alc_command() + ["compile", str(domain), str(scenario), "-o", str(folder)],
                   check=True, capture_output=True)
    return folder / f"{domain.stem}.json"


def artifacts(sizes: list[int], folder: Path) -> dict[str, tuple[Path, list[str]]]:
    out = {"restaurant": (_compile(RESTAURANT / "restaurant.al", RESTAURANT / "return_dish.al", folder / "shipped"),
                          SHIPPED_PLAN)}
    for n in sizes:
        here = folder / f"areas{n}"
        here.mkdir()
        (here / "restaurant.al").write_text(restaurant_gen.domain(n), encoding="utf-8")
        doors = [p for p in restaurant_gen._places(n) if p.startswith("d")]
        (here / "start.al").write_text("initially\n  has_location(rob1, a3).\n  in_hand(rob1, ds1).\n"
                                       + "".join(f"  -is_open({d}).\n  -locked({d}).\n" for d in doors),
                                       encoding="utf-8")
        out[f"restaurant_gen {n} areas"] = (_compile(here / "restaurant.al", here / "start.al", here / "out"), WALK)
    return out


def measure(manifest: Path, plan: list[str]) -> dict[str, float]:
    from alc.runtime.world import SimulatedWorld
    from alc.runtime.worldfile import Motion, WorldConfig

    started = time.perf_counter()
    world = SimulatedWorld(manifest, WorldConfig(motion=MappingProxyType({"default": Motion(0.0)})), 0)
    build = time.perf_counter() - started
    times = []
    for action in plan:
        started = time.perf_counter()
        world.execute(action)
        times.append(time.perf_counter() - started)
    assert all(h.outcome == "done" for h in world.trace), world.trace
    return {"build": build, "first": times[0], "later": statistics.median(times[1:])}


def main(argv=None) -> int:
    parser = harness.options(__doc__.splitlines()[0])
    args = parser.parse_args(argv)
    import clingo
    import numpy

    repeat = args.repeat or 3
    sizes = [10] if args.quick else [10, 100]
    results = {}
    with harness.reporting("bench_world", args, clingo, numpy) as out:
        with tempfile.TemporaryDirectory() as folder:
            for name, (manifest, plan) in artifacts(sizes, Path(folder)).items():
                runs = [measure(manifest, plan) for _ in range(repeat)]
                results[name] = {key: harness.median([r[key] for r in runs]) for key in runs[0]}
        print(f"{'domain':<28} {'build':>10} {'first':>10} {'later':>10}   (median of {repeat}, seconds)")
        for name, figures in results.items():
            print(f"{name:<28} {figures['build']:>10.4f} {figures['first']:>10.4f} {figures['later']:>10.4f}")
        for name, figures in results.items():
            out.figure("the simulated world's transition (no target)", f"{name}, a transition after the first",
                       figures["later"], "s")
        out.details["seconds"] = results
    return 0


if __name__ == "__main__":
    main(sys.argv[1:])
