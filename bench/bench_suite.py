"""The planning suite: alc's plan() against expert hand-written encodings, on
domains of the planning literature that alc does not ship.

    python bench/bench_suite.py [--json FILE] [--repeats N] [--only NAME] [--program] [--stats]
    python bench/bench_suite.py --instance DOMAIN SCENARIO   # another scenario of a suite domain
    python bench/bench_suite.py --table FILE                 # a --json file as a Markdown table

The instances are bench/suite/generate.py's INSTANCES: each domain's folder
holds its AL domain, its hand-written incremental encoding (hand.lp) and its
scenario files. For each instance, in one process:

1. check: one untimed plan of each side; both must find the shortest plan
   length that a breadth-first search over the instance's explicit state space
   finds (bench/suite/bfs.py, independent of both encodings), and both plans,
   replayed in that search's model, must reach the goal;
2. time: ``--repeats`` pairs, interleaved (alc, hand, alc, hand, ...), each
   the process CPU time of one side's planning:
   - alc: ``alc.explain.plan_scenario`` on the compiled domain and scenario, as
     ``alc plan`` calls it (compiling is done before, untimed, and reported
     apart): the clingo control, loading the program, grounding and solving
     horizon after horizon (grounded ahead, as plan() does) to the first
     satisfiable one;
   - hand: the hand-written encoding with the scenario's facts
     (bench/suite/scenario.py), in clingo's incremental way: one control,
     ``base``, then ``step(t)`` and ``check(t)`` for t = 0, 1, ..., solving under
     the external ``query(t)`` until the first satisfiable horizon; the control
     is freed inside the timing, as plan()'s is.
   Both sides get the same clingo options: those plan() passes for a domain
   with no defaults or CR rules.

Printed per instance: the median CPU seconds of each side, the ratio alc/hand of
the medians, and each side's median wall seconds of grounding and of solving
(clingo's ground and solve calls); at the end the geometric mean of the ratios.
``--program`` adds a third side to the pairs: the compiled alc program solved
as the hand-written side is, one step a ground call (the difference to alc's
figure is plan()'s driving: grounding ahead, settling the history first).
``--stats`` adds, untimed, the size of each side's ground program at the plan's
horizon (rules, atoms) from clingo's statistics.
"""

from __future__ import annotations

import argparse
import gc
import json
import math
import statistics
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
if str(ROOT) not in sys.path:   # run as a script: `python bench/bench_suite.py`
    sys.path.insert(0, str(ROOT))

import clingo  # noqa: E402

from alc.explain import plan_scenario  # noqa: E402
from alc.pipeline import compile_files  # noqa: E402
from alc.solve import Mode  # noqa: E402

from bench.common import provenance  # noqa: E402
from bench.suite import bfs, generate, scenario  # noqa: E402

SUITE = ROOT / "bench" / "suite"
MAX_STEPS = 70
# The options plan() passes to clingo for a domain with no defaults, no CR rules
# and no history to explain (alc.solve.Mode.arguments): the hand side gets them too.
ARGUMENTS = tuple(Mode().arguments(every_model=False, project=False))


@dataclass(frozen=True)
class Instance:
    name: str
    domain: str             # its folder under bench/suite, and its model in bench/suite/bfs.py
    scenario: Path

    @property
    def al(self) -> Path:
        return SUITE / self.domain / f"{self.domain}.al"

    @property
    def hand(self) -> Path:
        return SUITE / self.domain / "hand.lp"


def instances() -> list[Instance]:
    return [Instance(name, domain, generate.path(name)) for name, (domain, _) in generate.INSTANCES.items()]


@dataclass
class Run:
    cpu: float = 0.0
    ground: float = 0.0     # wall seconds in clingo's ground calls
    solve: float = 0.0      # wall seconds in clingo's solve calls
    length: int | None = None
    plan: list[str] = field(default_factory=list)


def run_alc(instance: Instance) -> tuple[float, Run]:
    """(compile seconds, the plan() run)."""
    started = time.process_time()
    compiled = compile_files(instance.al, instance.scenario)
    compile_seconds = time.process_time() - started
    gc.collect()
    started = time.process_time()
    result = plan_scenario(compiled, MAX_STEPS)
    cpu = time.process_time() - started
    if result.status != "found":
        raise SystemExit(f"{instance.name}: alc's plan() says {result.status}")
    plan = [action for step in result.plans[0] for action in step.actions]
    return compile_seconds, Run(cpu, result.timing.ground_seconds, result.timing.solve_seconds,
                                result.length, plan)


def hand_programs(instance: Instance) -> list[str]:
    return [instance.hand.read_text(encoding="utf-8"), scenario.facts(scenario.read(instance.scenario))]


def run_hand(programs: list[str], stats: bool = False) -> tuple[Run, dict]:
    """Solve the hand-written encoding incrementally to its first satisfiable
    horizon; with ``stats``, also clingo's statistics of its ground program."""
    return solve_incrementally(programs, lambda t: [("step", [clingo.Number(t)]), ("check", [clingo.Number(t)])],
                               stats)


def solve_incrementally(programs: list[str], parts, stats: bool = False) -> tuple[Run, dict]:
    """Ground base, then the parts ``parts(t)`` for t = 0, 1, ..., one step a
    call, solving under query(t) after each until the first satisfiable
    horizon; the plan is read off occurs/2 (the hand-written side's actions)."""
    gc.collect()
    run = Run()
    started = time.process_time()
    control = clingo.Control(list(ARGUMENTS) + ["--stats"] * stats, logger=lambda code, message: None)
    for text in programs:
        control.add("base", [], text)
    mark = time.perf_counter()
    control.ground([("base", [])])
    run.ground += time.perf_counter() - mark
    for t in range(MAX_STEPS + 1):
        mark = time.perf_counter()
        control.ground(parts(t))
        run.ground += time.perf_counter() - mark
        query = clingo.Function("query", [clingo.Number(t)])
        control.assign_external(query, True)
        found: list[list[tuple[int, str]]] = []
        mark = time.perf_counter()
        control.solve(on_model=lambda model: found.append(sorted(
            (s.arguments[1].number, str(s.arguments[0])) for s in model.symbols(atoms=True)
            if s.match("occurs", 2))))
        run.solve += time.perf_counter() - mark
        control.release_external(query)
        if found:
            run.length, run.plan = t, [action for _, action in found[0]]
            break
    sizes = _sizes(control) if stats else {}
    del control
    run.cpu = time.process_time() - started
    return run, sizes


def run_program(compiled) -> Run:
    """The compiled alc program solved as the hand-written side is, one step a
    ground call, with the parts plan() grounds: what the program costs apart
    from plan()'s way of driving it (grounding ahead, settling the history)."""
    mode = _plan_mode(compiled)
    return solve_incrementally(compiled.programs(), mode.parts)[0]


def _plan_mode(compiled) -> Mode:
    return Mode(sequential=True, restoring=compiled.model.restoring, interface=False,
                records=compiled.lowered_scenario.current_step)


def _sizes(control: clingo.Control) -> dict:
    """Rules and atoms of the ground program: clingo's statistics of the last
    solve (a solve with every query false, if none has run)."""
    if not control.statistics.get("problem"):
        control.solve()
    lp = control.statistics["problem"]["lp"]
    return {"rules": int(lp["rules"]), "atoms": int(lp["atoms"])}


def alc_sizes(instance: Instance, horizon: int) -> dict:
    """The compiled program's ground size with plan()'s parts for steps 0 to
    ``horizon`` (plan() itself grounds further ahead)."""
    compiled = compile_files(instance.al, instance.scenario)
    mode = _plan_mode(compiled)
    control = clingo.Control(list(ARGUMENTS) + ["--stats"], logger=lambda code, message: None)
    for text in compiled.programs():
        control.add("base", [], text)
    control.ground([("base", [])] + [part for t in range(horizon + 1) for part in mode.parts(t)])
    control.solve()
    return _sizes(control)


def hand_sizes(instance: Instance, horizon: int) -> dict:
    control = clingo.Control(list(ARGUMENTS) + ["--stats"], logger=lambda code, message: None)
    for text in hand_programs(instance):
        control.add("base", [], text)
    control.ground([("base", [])] + [(part, [clingo.Number(t)]) for t in range(horizon + 1)
                                     for part in ("step", "check")])
    control.solve()
    return _sizes(control)


def check(instance: Instance, alc: Run, hand: Run) -> tuple[int, int]:
    """The breadth-first search's shortest length, and its states; SystemExit if
    either side found another length or a plan the search's model refutes."""
    data = scenario.read(instance.scenario)
    length, states = bfs.shortest(instance.domain, data)
    if not (alc.length == hand.length == length):
        raise SystemExit(f"{instance.name}: shortest plan length: breadth-first search {length},"
                         f" alc {alc.length}, hand-written {hand.length}")
    for side, run in (("alc", alc), ("hand-written", hand)):
        if not bfs.replay(instance.domain, data, run.plan):
            raise SystemExit(f"{instance.name}: the {side} plan {run.plan} does not reach the goal"
                             " in the breadth-first search's model")
    return length, states


def measure(instance: Instance, repeats: int, stats: bool, program: bool) -> dict:
    programs = hand_programs(instance)
    _, alc_first = run_alc(instance)
    hand_first, _ = run_hand(programs)
    length, states = check(instance, alc_first, hand_first)
    compiles, alc_runs, hand_runs, program_runs = [], [], [], []
    compiled = compile_files(instance.al, instance.scenario) if program else None
    for _ in range(repeats):
        compile_seconds, run = run_alc(instance)
        compiles.append(compile_seconds)
        alc_runs.append(run)
        hand_runs.append(run_hand(programs)[0])
        if program:
            program_runs.append(run_program(compiled))
            if program_runs[-1].length != length:
                raise SystemExit(f"{instance.name}: the compiled program in the step-by-step loop finds"
                                 f" length {program_runs[-1].length}, not {length}")
    median = statistics.median
    row = {
        "name": instance.name, "domain": instance.domain, "length": length, "bfs_states": states,
        "objects": sum(len(v) for v in scenario.read(instance.scenario).objects.values()),
        "repeats": repeats, "compile_cpu": median(compiles),
        "alc_cpu": median(r.cpu for r in alc_runs), "hand_cpu": median(r.cpu for r in hand_runs),
        "alc_ground": median(r.ground for r in alc_runs), "alc_solve": median(r.solve for r in alc_runs),
        "hand_ground": median(r.ground for r in hand_runs), "hand_solve": median(r.solve for r in hand_runs),
        "alc_cpu_runs": [r.cpu for r in alc_runs], "hand_cpu_runs": [r.cpu for r in hand_runs],
    }
    row["ratio"] = row["alc_cpu"] / row["hand_cpu"]
    if program:
        row["program_cpu"] = median(r.cpu for r in program_runs)
        row["program_ground"] = median(r.ground for r in program_runs)
        row["program_solve"] = median(r.solve for r in program_runs)
    if stats:
        row["alc_size"] = alc_sizes(instance, length)
        row["hand_size"] = hand_sizes(instance, length)
    return row


HEADER = (f"{'instance':<14}{'objs':>5}{'len':>5}{'alc s':>9}{'hand s':>9}{'ratio':>8}"
          f"{'alc gr':>9}{'alc so':>9}{'hand gr':>9}{'hand so':>9}")


def line(row: dict) -> str:
    text = (f"{row['name']:<14}{row['objects']:>5}{row['length']:>5}{row['alc_cpu']:>9.3f}{row['hand_cpu']:>9.3f}"
            f"{row['ratio']:>7.2f}x{row['alc_ground']:>9.3f}{row['alc_solve']:>9.3f}"
            f"{row['hand_ground']:>9.3f}{row['hand_solve']:>9.3f}")
    if "program_cpu" in row:
        text += f"   step by step: {row['program_cpu']:.3f} s, {row['program_cpu'] / row['hand_cpu']:.2f}x hand"
    if "alc_size" in row:
        a, h = row["alc_size"], row["hand_size"]
        text += (f"   rules {a['rules']}/{h['rules']} = {a['rules'] / h['rules']:.2f}x,"
                 f" atoms {a['atoms']}/{h['atoms']} = {a['atoms'] / h['atoms']:.2f}x")
    return text


def markdown(results: dict) -> str:
    """The table of docs/performance.md, from a --json file's contents."""
    program = all("program_cpu" in r for r in results["rows"])
    sizes = all("alc_size" in r for r in results["rows"])
    head = ["instance", "objects", "length (BFS states)", "alc s", "hand s", "alc/hand",
            "alc ground / solve s", "hand ground / solve s"]
    head += ["step by step / hand"] * program + ["ground rules alc/hand"] * sizes
    lines = ["| " + " | ".join(head) + " |", "|" + " --- |" * len(head)]
    for r in results["rows"]:
        cells = [r["name"], str(r["objects"]), f"{r['length']} ({r['bfs_states']:,})", f"{r['alc_cpu']:.3f}",
                 f"{r['hand_cpu']:.3f}", f"**{r['ratio']:.2f}x**", f"{r['alc_ground']:.3f} / {r['alc_solve']:.3f}",
                 f"{r['hand_ground']:.3f} / {r['hand_solve']:.3f}"]
        if program:
            cells.append(f"{r['program_cpu'] / r['hand_cpu']:.2f}x")
        if sizes:
            cells.append(f"{r['alc_size']['rules'] / r['hand_size']['rules']:.2f}x")
        lines.append("| " + " | ".join(cells) + " |")
    worst = max(results["rows"], key=lambda r: r["ratio"])
    lines.append(f"\nGeometric mean of alc/hand: **{results['geometric_mean']:.2f}x**; worst"
                 f" {worst['ratio']:.2f}x ({worst['name']}).")
    return "\n".join(lines)


def geometric_mean(values) -> float:
    values = list(values)
    return math.exp(sum(math.log(v) for v in values) / len(values))


def main(argv: list[str] | None = None) -> int:
    options = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    options.add_argument("--json", type=Path, metavar="FILE", help="also write the results to FILE")
    options.add_argument("--repeats", type=int, default=5, metavar="N",
                         help="timed pairs per instance; medians are reported (default 5)")
    options.add_argument("--only", metavar="NAME", help="only the instances whose name holds NAME")
    options.add_argument("--instance", nargs=2, action="append", metavar=("DOMAIN", "SCENARIO"),
                         help="run this scenario of a suite domain (its folder's name) instead of the"
                              " suite's; repeatable")
    options.add_argument("--program", action="store_true",
                         help="also time, interleaved, the compiled alc program solved step by step as the"
                              " hand-written side is (without plan()'s grounding ahead)")
    options.add_argument("--table", type=Path, metavar="FILE",
                         help="print the results of a --json FILE as a Markdown table, and exit")
    options.add_argument("--stats", action="store_true",
                         help="also each side's ground program size at the plan's horizon (untimed)")
    args = options.parse_args(argv)
    if args.table:
        try:
            print(markdown(json.loads(args.table.read_text(encoding="utf-8"))))
        except (OSError, ValueError, KeyError) as error:
            options.error(f"{args.table}: not a results file of this benchmark ({error})")
        return 0
    if args.repeats < 1:
        options.error("--repeats must be at least 1")
    if args.instance:
        unknown = sorted({domain for domain, _ in args.instance} - set(bfs.MODELS))
        if unknown:
            options.error(f"no suite domain {', '.join(unknown)} (the domains: {', '.join(sorted(bfs.MODELS))})")
        missing = [path for _, path in args.instance if not Path(path).is_file()]
        if missing:
            options.error(f"no scenario file {', '.join(missing)}")
        found = [Instance(Path(path).stem, domain, Path(path)) for domain, path in args.instance]
    else:
        found = instances()
    chosen = [i for i in found if args.only is None or args.only in i.name]
    if not chosen:
        options.error(f"no instance's name holds {args.only!r}")
    where = provenance(clingo)
    print(f"bench_suite: {where}")
    print(f"clingo options of both sides: {' '.join(ARGUMENTS)}; {args.repeats} interleaved pair(s) per"
          " instance, median CPU seconds; gr/so: median wall seconds in grounding/solving")
    print(HEADER)
    rows = []
    for instance in chosen:
        row = measure(instance, args.repeats, args.stats, args.program)
        rows.append(row)
        print(line(row), flush=True)
    mean = geometric_mean(r["ratio"] for r in rows)
    worst = max(rows, key=lambda r: r["ratio"])
    print(f"geometric mean of alc/hand over {len(rows)} instance(s): {mean:.2f}x;"
          f" worst {worst['ratio']:.2f}x ({worst['name']})")
    if args.json:
        args.json.write_text(json.dumps({"provenance": where, "clingo_options": list(ARGUMENTS),
                                         "max_steps": MAX_STEPS, "rows": rows,
                                         "geometric_mean": mean}, indent=1) + "\n", encoding="utf-8")
        print(f"wrote {args.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
