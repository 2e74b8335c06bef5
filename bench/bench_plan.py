"""Planning time of compiled AL domains against hand-written ASP encodings.

    python -m bench.bench_plan             # every instance, median of 5
    python -m bench.bench_plan --quick     # restaurant and tower5_reverse, once
    python -m bench.bench_plan --analyze   # also sizes, ground rules by rule, hand variants

Instances: restaurant/return_dish, blocks/tower5_reverse, blocks/tower7_build,
and generated blocks instances (bench/gen.py; --generated BLOCKS SEED). For each,
in one process, after one untimed warm-up round, repeated --repeat times:

- alc plan(): ``alc.pipeline.compile_files(domain, scenario)`` (timed apart, as
  "compile"), then ``alc.explain.plan_scenario``, which ``alc plan`` calls
  (``alc.solve.plan``: sequential, the default CR semantics, optimising when the
  domain has CR rules or defaults, with a diagnosis to fall back on when it has
  exogenous actions); its planning time is the time of that call: the clingo
  control, grounding, the consistency check of the history, and solving one
  horizon after another (grounded ahead) until the first satisfiable one. After
  two untimed plans of the instance, plan() has seen the programs' texts and adds
  them as the statements clingo parsed them into (as when a robot replans); "cold" is the
  same call with that forgotten, as the first plan of a process (``alc plan``);
- hand-written: the encoding of the same domain below (HAND_ENCODINGS), with the
  instance's facts read from the same scenario file, solved by
  ``solve_incrementally``: one control, ``base`` grounded, then ``step(t)`` and
  ``check(t)`` for t = 0, 1, ... with the external ``query(t)`` assigned true,
  until the first satisfiable horizon; the control is freed inside the timing,
  as plan()'s is;
- alc program, same loop: the compiled program solved by that same
  ``solve_incrementally`` (with the parts plan() grounds, satisfiability only),
  which separates the cost of the encoding from the cost of plan()'s driving.

Wall and process CPU time are both printed (the CPU time is less disturbed by
other load on the machine); each figure is the median of the runs; the target is
alc plan() / hand-written within 1.1x. Every side must find the same plan length,
and the hand-written plan, replayed as happenings in the alc program, must reach
the goal, or the benchmark fails.
"""

from __future__ import annotations

import gc
import hashlib
import re
import statistics
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

import clingo

from alc.explain import plan_scenario
from alc.lower import OCCURS
from alc.pipeline import compile_files
from alc.solve import Mode, programs_forgotten

from bench import harness
from bench.gen import blocks_scenario

ROOT = Path(__file__).absolute().parent.parent
DOMAINS = ROOT / "domains"
TARGET_RATIO = 1.1
MAX_STEPS = 30

# --- the hand-written encodings ---------------------------------------------------
#
# Written as one would for clingo directly: fluents as holds(F, t) and actions as
# occurs(A, t) for the action between steps t-1 and t; exactly one action per
# step; inertia as explicit frame axioms (a fluent keeps its value unless an
# action of the step changes it); executability conditions and uniqueness as
# integrity constraints; derived fluents as rules. The initial state is the
# scenario's positive facts under the closed-world assumption; every other
# fluent is false at step 0. Parts: base, step(t) for t >= 0 (the transition
# rules carry t > 0), check(t) with #external query(t).

HAND_BLOCKS = """
#program base.
location(tab).
location(B) :- block(B).
holds(F, 0) :- init(F).

#program step(t).
% exactly one action per step
1 { occurs(put(B, L), t) : block(B), location(L), B != L } 1 :- t > 0.
% effect, and inertia: a block stays where it is unless it is moved
holds(on(B, L), t) :- occurs(put(B, L), t).
moved(B, t) :- occurs(put(B, _), t).
holds(on(B, L), t) :- holds(on(B, L), t-1), not moved(B, t), t > 0.
% the defined fluent covered
covered(X, t) :- holds(on(_, X), t), block(X).
% executability
:- occurs(put(B, _), t), covered(B, t-1).
:- occurs(put(_, L), t), covered(L, t-1).
:- occurs(put(B, L), t), holds(on(B, L), t-1).
% state constraints: one place per block, at most one block on a block
:- holds(on(B, L1), t), holds(on(B, L2), t), L1 < L2.
:- holds(on(B1, X), t), holds(on(B2, X), t), block(X), B1 < B2.

#program check(t).
#external query(t).
:- query(t), goal(F), not holds(F, t).
:- query(t), goal_not(F), holds(F, t).
"""

HAND_RESTAURANT = """
#program base.
% sorts and objects
robot(rob1). person(p1). room(dining; kitchen). floor(f1). area(a1; a2; a3; a4).
door(d2). table(t1; t2). chair(c1). dish(ds1).
class(table; chair; dish; furniture). color(white; brown). size(small; medium; large).
object(X) :- table(X).   object(X) :- chair(X).   object(X) :- dish(X).
place(X) :- area(X).     place(X) :- door(X).
location(X) :- place(X). location(X) :- room(X).  location(X) :- floor(X).
% the map
connected(a1, a2). connected(a2, d2). connected(d2, a3). connected(a3, a4).
connected(X, Y) :- connected(Y, X).
belongs(a1, dining). belongs(a2, dining). belongs(a3, kitchen). belongs(a4, kitchen).
belongs(dining, f1). belongs(kitchen, f1).
belongs(X, Z) :- belongs(X, Y), belongs(Y, Z).
% classes (the CR rule that may assign a class is for explanations; no planning needs it)
subclass(table, furniture). subclass(chair, furniture).
is_a(O, table) :- table(O).  is_a(O, chair) :- chair(O).  is_a(O, dish) :- dish(O).
member(O, C) :- is_a(O, C).
member(O, C2) :- member(O, C1), subclass(C1, C2).
class_known(O) :- is_a(O, _).
:- object(O), not class_known(O).
% the agent's actions (the exogenous lock(D) has no happening and is left out)
act(move(R, L)) :- robot(R), location(L).
act(pickup(R, O)) :- robot(R), object(O).
act(putdown(R, O)) :- robot(R), object(O).
act(open(R, D)) :- robot(R), door(D).
act(seat_person(R, P, T)) :- robot(R), person(P), table(T).
act(search_person(R, A)) :- robot(R), area(A).
act(ask_unlock(R, D)) :- robot(R), door(D).
% the initial state (the scenario gives it whole: the defaults are not needed)
holds(F, 0) :- init(F).

#program step(t).
1 { occurs(A, t) : act(A) } 1 :- t > 0.

% where a thing stands (at the level of places): moved there, seated there,
% carried there, or where it stood
holds(has_location(R, L), t) :- occurs(move(R, L), t).
holds(has_location(P, L), t) :- occurs(seat_person(_, P, T), t), holds(has_location(T, L), t-1), place(L).
holds(has_location(O, L), t) :- holds(in_hand(R, O), t), holds(has_location(R, L), t), place(L).
relocated(R, t) :- occurs(move(R, _), t).
relocated(P, t) :- occurs(seat_person(_, P, _), t).
relocated(O, t) :- holds(in_hand(_, O), t).
holds(has_location(X, L), t) :- holds(has_location(X, L), t-1), place(L), not relocated(X, t), t > 0.
% rooms and floors
holds(has_location(X, L2), t) :- holds(has_location(X, L1), t), belongs(L1, L2).

holds(in_hand(R, O), t) :- occurs(pickup(R, O), t).
holds(in_hand(R, O), t) :- holds(in_hand(R, O), t-1), not occurs(putdown(R, O), t), t > 0.
holds(is_open(D), t) :- occurs(open(_, D), t), not holds(locked(D), t-1).
holds(is_open(D), t) :- holds(is_open(D), t-1), t > 0.
holds(locked(D), t) :- holds(locked(D), t-1), not occurs(ask_unlock(_, D), t), t > 0.
holds(located(R, P), t) :- occurs(search_person(R, A), t), holds(has_location(P, A), t-1), person(P).
holds(located(R, P), t) :- holds(located(R, P), t-1), t > 0.
% defined fluents
holds(can_move(R, L2), t) :- holds(has_location(R, L1), t), connected(L1, L2), robot(R).
holds(has_color(O, white), t) :- member(O, table).
holds(has_size(O, medium), t) :- member(O, table).
holds(has_wheels(O, 4), t) :- member(O, table), not holds(has_location(O, kitchen), t).
holds(has_color(O, white), t) :- member(O, chair).
holds(has_size(O, medium), t) :- member(O, chair).
holds(has_wheels(O, 0), t) :- member(O, chair).
holds(has_color(O, white), t) :- member(O, dish).
holds(has_size(O, small), t) :- member(O, dish).
holds(has_wheels(O, 0), t) :- member(O, dish).

% one location per level, none in a room at a door, one object in hand
:- holds(has_location(X, L1), t), holds(has_location(X, L2), t), place(L1), place(L2), L1 < L2.
:- holds(has_location(X, L1), t), holds(has_location(X, L2), t), room(L1), room(L2), L1 < L2.
:- holds(has_location(X, L1), t), holds(has_location(X, L2), t), floor(L1), floor(L2), L1 < L2.
:- holds(has_location(X, D), t), door(D), holds(has_location(X, R), t), room(R).
:- holds(in_hand(R, O1), t), holds(in_hand(R, O2), t), O1 < O2.
% furniture is not carried
:- holds(in_hand(_, O), t), table(O).
:- holds(in_hand(_, O), t), chair(O).

% executability
:- occurs(move(R, L), t), holds(has_location(R, L), t-1).
:- occurs(move(R, L), t), not holds(can_move(R, L), t-1).
:- occurs(move(R, L), t), holds(has_location(R, D), t-1), door(D), not holds(is_open(D), t-1), L != D.
:- occurs(pickup(R, O), t), holds(has_location(R, L), t-1), place(L), not holds(has_location(O, L), t-1).
:- occurs(pickup(R, _), t), holds(in_hand(R, _), t-1).
:- occurs(putdown(R, O), t), not holds(in_hand(R, O), t-1).
:- occurs(open(R, D), t), holds(is_open(D), t-1).
:- occurs(open(R, D), t), not holds(has_location(R, D), t-1).
:- occurs(ask_unlock(R, D), t), not holds(locked(D), t-1).
:- occurs(ask_unlock(R, D), t), not holds(has_location(R, D), t-1).
:- occurs(search_person(R, A), t), not holds(has_location(R, A), t-1).
:- occurs(seat_person(R, P, _), t), not holds(located(R, P), t-1).
:- occurs(seat_person(R, P, _), t), holds(has_location(R, L), t-1), place(L), not holds(has_location(P, L), t-1).
:- occurs(seat_person(_, P, T), t), holds(has_location(P, L), t-1), holds(has_location(T, L), t-1), place(L).

#program check(t).
#external query(t).
:- query(t), goal(F), not holds(F, t).
:- query(t), goal_not(F), holds(F, t).
"""

# The domain files the hand-written encodings were written for (sha256 of the
# file): a different file is reported, as the figures may then compare two
# different domains.
WRITTEN_FOR = {
    "restaurant": "d2f3f030f08db01e931511b2cc1293e7cce77c43de9243682a36d71eba73ba13",
    "blocks": "068e6fbc708f417040ad78bb158dfff93cd59336864565425b6cc2133af1e239",
}

HAND_ENCODINGS = {"blocks": HAND_BLOCKS, "restaurant": HAND_RESTAURANT}


# --- reading a scenario file for the hand-written side -------------------------------

_COMMENT = re.compile(r"%\*.*?\*%|%[^\n]*", re.S)
_SECTION = re.compile(r"\b(sorts|objects|statics|fluents|actions|laws|initially|history|goal)\b")
_LITERAL = re.compile(r"(-?)\s*([a-z]\w*)\s*\(([^()]*)\)")
_OBJECTS = re.compile(r"([\w\s,]+):\s*(\w+)\s*\.")


def _sections(text: str) -> dict[str, str]:
    parts = _SECTION.split(_COMMENT.sub(" ", text))
    found: dict[str, str] = {}
    for keyword, body in zip(parts[1::2], parts[2::2]):
        found[keyword] = found.get(keyword, "") + body
    return found


def scenario_facts(path: Path) -> str:
    """The instance as facts for a hand-written encoding: its objects as sort facts,
    its positive initial facts as init(F), its goal as goal(F) and goal_not(F)."""
    found = _sections(path.read_text(encoding="utf-8"))
    if found.get("history", "").strip():
        raise ValueError(f"{path}: the hand-written encodings take no history")
    facts = ["#program base."]
    for names, sort in _OBJECTS.findall(found.get("objects", "")):
        facts += [f"{sort}({name.strip()})." for name in names.split(",")]
    for negated, name, args in _LITERAL.findall(found.get("initially", "")):
        if not negated:  # false by the closed-world assumption
            facts.append(f"init({name}({_args(args)})).")
    for negated, name, args in _LITERAL.findall(found.get("goal", "")):
        facts.append(f"{'goal_not' if negated else 'goal'}({name}({_args(args)})).")
    return "\n".join(facts) + "\n"


def _args(text: str) -> str:
    return ",".join(a.strip() for a in text.split(","))


# --- solving ---------------------------------------------------------------------------

@dataclass
class Run:
    seconds: float                   # wall time
    length: int | None
    plan: list[str] = field(default_factory=list)
    ground: float = 0.0
    solve: float = 0.0
    stats: dict = field(default_factory=dict)
    cpu: float = 0.0                 # process CPU time, less disturbed by other load
    load: float = 0.0                # clingo.Control() and add(): parsing the program text
    ground_base: float = 0.0         # of ground: the base part


def _statistics(control: clingo.Control) -> dict:
    s = control.statistics
    lp, generator = s["problem"]["lp"], s["problem"]["generator"]
    solvers = s["accu"]["solving"]["solvers"]
    return {"atoms": int(lp["atoms"]), "rules": int(lp["rules"]), "bodies": int(lp["bodies"]),
            "vars": int(generator["vars"]), "constraints": int(generator["constraints"]),
            "choices": int(solvers["choices"]), "conflicts": int(solvers["conflicts"])}


def hand_parts(t: int) -> tuple[str, ...]:
    """The parts of a hand-written encoding, at every step."""
    return ("step", "check")


def solve_incrementally(programs: list[str], parts, max_steps: int = MAX_STEPS,
                        arguments: tuple[str, ...] = ("--models=1",), stats: bool = False) -> Run:
    """Ground base, then ``parts(t)`` (their names) for t = 0, 1, ...; solve under
    query(t) until the first satisfiable horizon. Returns the horizon as the plan
    length."""
    started, cpu = time.perf_counter(), time.process_time()
    control = clingo.Control(list(arguments) + (["--stats"] if stats else []),
                             logger=lambda code, message: None)
    for text in programs:
        control.add("base", [], text)
    run = Run(0.0, None, load=time.perf_counter() - started)
    mark = time.perf_counter()
    control.ground([("base", [])])
    run.ground += time.perf_counter() - mark
    run.ground_base = run.ground
    for t in range(max_steps + 1):
        number = clingo.Number(t)
        mark = time.perf_counter()
        control.ground([(part, [number]) for part in parts(t)])
        run.ground += time.perf_counter() - mark
        query = clingo.Function("query", [number])
        control.assign_external(query, True)
        found: list[list[str]] = []
        mark = time.perf_counter()
        control.solve(on_model=lambda model: found.append(
            sorted(str(s) for s in model.symbols(atoms=True)
                   if (s.name == "occurs" or s.name.startswith(OCCURS)) and s.positive)))
        run.solve += time.perf_counter() - mark
        control.release_external(query)
        if found:
            run.length, run.plan = t, found[0]
            break
    paused = (time.perf_counter(), time.process_time())
    if stats:   # read, not timed
        run.stats = _statistics(control)
    untimed = (time.perf_counter() - paused[0], time.process_time() - paused[1])
    # Freed inside the timing, as plan()'s control is when plan() returns (about
    # 0.2 ms for the hand-written restaurant, 0.5 ms for the compiled one).
    del control
    run.seconds = time.perf_counter() - started - untimed[0]
    run.cpu = time.process_time() - cpu - untimed[1]
    return run


def alc_parts(compiled, records: bool = True):
    """The parts plan() grounds at step t, by name, as a function of t: its mode's
    (sequential, the default CR semantics, no interface), with the history's parts
    up to the current step, or (``records`` False, for happenings added after it)
    at every step."""
    now = compiled.lowered_scenario.current_step if records else None
    mode = Mode(sequential=True, restoring=compiled.model.restoring, interface=False, records=now)
    return lambda t: tuple(name for name, _ in mode.parts(t))


def run_alc(domain: Path, scenario: Path, cold: bool = False) -> tuple[float, Run]:
    """Compile (timed apart), then plan as `alc plan` does (alc.explain.plan_scenario:
    alc.solve.plan, with a diagnosis to fall back on where the domain has
    exogenous actions); ``cold``: as the first plan of a process, with no program
    text seen before (alc.solve.programs_forgotten)."""
    if cold:
        with programs_forgotten():
            return run_alc(domain, scenario)
    gc.collect()
    started = time.perf_counter()
    compiled = compile_files(domain, scenario)
    compile_seconds = time.perf_counter() - started
    gc.collect()
    started, cpu = time.perf_counter(), time.process_time()
    result = plan_scenario(compiled, MAX_STEPS)
    seconds, cpu = time.perf_counter() - started, time.process_time() - cpu
    if result.status != "found":
        raise SystemExit(f"{scenario}: alc plan() says {result.status}")
    steps = [f"{s.step}:{','.join(s.actions)}" for s in result.plans[0]] if result.plans else []
    return compile_seconds, Run(seconds, result.length, steps, result.timing.ground_seconds,
                                result.timing.solve_seconds, cpu=cpu)


# The compiled program in the hand-written side's loop: satisfiability only, so
# that a #minimize of CR rules or defaults (which plan() optimises) is ignored.
PROGRAM_ARGUMENTS = ("--models=1", "--opt-mode=ignore")


def run_alc_program(domain: Path, scenario: Path, stats: bool = False) -> Run:
    compiled = compile_files(domain, scenario)
    gc.collect()
    return solve_incrementally(compiled.programs(), alc_parts(compiled), arguments=PROGRAM_ARGUMENTS,
                               stats=stats)


def run_hand(family: str, scenario: Path, stats: bool = False) -> Run:
    programs = [HAND_ENCODINGS[family], scenario_facts(scenario)]
    gc.collect()
    return solve_incrementally(programs, hand_parts, stats=stats)


# --- instances -----------------------------------------------------------------------------

@dataclass(frozen=True)
class Instance:
    name: str
    family: str
    domain: Path
    scenario: Path


# Generated blocks instances (blocks, seed), bench/gen.py's blocks_scenario: 10
# blocks with a 10-step plan, and 15 blocks with a 14-step plan, the largest
# that keeps a run of the alc side within a few seconds (20 blocks, seed 1, an
# 18-step plan, took 83 s).
GENERATED_BLOCKS = ((10, 4), (15, 2))


def instances(folder: Path, quick: bool, generated) -> list[Instance]:
    restaurant = DOMAINS / "restaurant"
    blocks = DOMAINS / "blocks"
    found = [Instance("restaurant/return_dish", "restaurant", restaurant / "restaurant.al",
                      restaurant / "return_dish.al"),
             Instance("blocks/tower5_reverse", "blocks", blocks / "blocks.al", blocks / "tower5_reverse.al")]
    if quick:
        return found
    found.append(Instance("blocks/tower7_build", "blocks", blocks / "blocks.al", blocks / "tower7_build.al"))
    for n_blocks, seed in generated:
        path = folder / f"generated{n_blocks}_seed{seed}.al"
        path.write_text(blocks_scenario(n_blocks, seed), encoding="utf-8")
        found.append(Instance(f"blocks/generated{n_blocks} (seed {seed})", "blocks",
                              blocks / "blocks.al", path))
    return found


def replay_hand_plan(instance: Instance, plan: list[str], length: int) -> None:
    """Check the hand-written encoding's plan under alc's semantics: replayed as
    happenings in the compiled alc program, it must reach the goal at its length."""
    happenings = ["#program base."]
    for atom in plan:
        symbol = clingo.parse_term(atom)
        action, step = symbol.arguments
        happenings.append(f"hpd({action}, {step.number - 1}).")
    compiled = compile_files(instance.domain, instance.scenario)
    run = solve_incrementally(compiled.programs() + ["\n".join(happenings) + "\n"],
                              alc_parts(compiled, records=False), arguments=PROGRAM_ARGUMENTS)
    if run.length != length:
        raise SystemExit(f"{instance.name}: the hand-written plan {plan} does not reach the goal"
                         f" in the alc program at step {length} (first horizon: {run.length})")


def warm_up(instance: Instance) -> None:
    """One untimed round: the Lark parser, the templates and clingo loaded."""
    run_alc(instance.domain, instance.scenario)
    run_alc_program(instance.domain, instance.scenario)
    run_hand(instance.family, instance.scenario)


def measure(instance: Instance, repeat: int) -> dict:
    compiles, alc_runs, cold_runs, program_runs, hand_runs = [], [], [], [], []
    for _ in range(2):   # untimed: alc has seen the instance's texts twice, and keeps them parsed
        run_alc(instance.domain, instance.scenario)
    for _ in range(repeat):
        compile_seconds, alc_run = run_alc(instance.domain, instance.scenario)
        compiles.append(compile_seconds)
        alc_runs.append(alc_run)
        cold_runs.append(run_alc(instance.domain, instance.scenario, cold=True)[1])
        program_runs.append(run_alc_program(instance.domain, instance.scenario))
        hand_runs.append(run_hand(instance.family, instance.scenario))
    lengths = {("alc", r.length) for r in alc_runs + cold_runs} \
        | {("alc-program", r.length) for r in program_runs} | {("hand", r.length) for r in hand_runs}
    by_side = {side: {length for s, length in lengths if s == side} for side in ("alc", "alc-program", "hand")}
    if any(len(v) != 1 for v in by_side.values()) or len({next(iter(v)) for v in by_side.values()}) != 1 \
            or None in by_side["alc"]:
        raise SystemExit(f"{instance.name}: the plan lengths differ: {by_side}")
    replay_hand_plan(instance, hand_runs[0].plan, hand_runs[0].length)
    digest = hashlib.sha256(instance.domain.read_bytes()).hexdigest()
    if digest != WRITTEN_FOR[instance.family]:
        print(f"WARNING: {instance.domain} is not the file the hand-written {instance.family} encoding"
              f" was written for (sha256 {digest[:12]}, not {WRITTEN_FOR[instance.family][:12]}):"
              " the two sides may encode different domains")
    median = statistics.median
    row = {
        "name": instance.name, "runs": repeat, "length": alc_runs[0].length,
        "compile": median(compiles),
        "alc": median(r.seconds for r in alc_runs),
        "alc_cpu": median(r.cpu for r in alc_runs),
        "cold": median(r.seconds for r in cold_runs),
        "cold_cpu": median(r.cpu for r in cold_runs),
        "cold_ground": median(r.ground for r in cold_runs),
        "cold_solve": median(r.solve for r in cold_runs),
        "program_cpu": median(r.cpu for r in program_runs),
        "hand_cpu": median(r.cpu for r in hand_runs),
        "alc_ground": median(r.ground for r in alc_runs),
        "alc_solve": median(r.solve for r in alc_runs),
        "program": median(r.seconds for r in program_runs),
        "program_ground": median(r.ground for r in program_runs),
        "program_solve": median(r.solve for r in program_runs),
        "program_load": median(r.load for r in program_runs),
        "program_ground_base": median(r.ground_base for r in program_runs),
        "hand_load": median(r.load for r in hand_runs),
        "hand_ground_base": median(r.ground_base for r in hand_runs),
        "hand": median(r.seconds for r in hand_runs),
        "hand_ground": median(r.ground for r in hand_runs),
        "hand_solve": median(r.solve for r in hand_runs),
        "alc_plan": alc_runs[0].plan, "hand_plan": hand_runs[0].plan,
    }
    row["ratio"] = row["alc"] / row["hand"]
    row["ratio_cpu"] = row["alc_cpu"] / row["hand_cpu"]
    return row


def report(row: dict) -> None:
    verdict = "met" if row["ratio"] <= TARGET_RATIO else "NOT met"
    print(f"{row['name']}: plan length {row['length']} on every side (median of {row['runs']})")
    print(f"  {'':<26}{'wall s':>9}{'cpu s':>9}{'ground s':>10}{'solve s':>9}")
    print(f"  {'compile (alc, apart)':<26}{row['compile']:>9.4f}")
    for label, key in (("alc plan()", "alc"), ("alc plan(), cold", "cold"), ("alc program, same loop", "program"),
                       ("hand-written", "hand")):
        print(f"  {label:<26}{row[key]:>9.4f}{row[key + '_cpu']:>9.4f}{row[key + '_ground']:>10.4f}"
              f"{row[key + '_solve']:>9.4f}")
    print(f"  of the wall time, loading (Control and add) / grounding base: alc program"
          f" {row['program_load']:.4f} / {row['program_ground_base']:.4f} s, hand"
          f" {row['hand_load']:.4f} / {row['hand_ground_base']:.4f} s")
    print(f"  ratio alc/hand = {row['ratio']:.2f}x wall, {row['ratio_cpu']:.2f}x cpu"
          f"  (alc program in the same loop / hand = {row['program'] / row['hand']:.2f}x wall,"
          f" {row['program_cpu'] / row['hand_cpu']:.2f}x cpu); target within {TARGET_RATIO}x: {verdict}")
    print(f"  cold (the first plan of a process: alc's programs not seen before) / hand ="
          f" {row['cold'] / row['hand']:.2f}x wall, {row['cold_cpu'] / row['hand_cpu']:.2f}x cpu")
    sys.stdout.flush()


# --- analysis: grounding sizes, and what the rules of the compiled program cost -------------
#
# Three views of where the alc program's time goes, beside the hand-written one:
# 1. clingo's statistics of the whole run (atoms, rules, solver variables, ...);
# 2. ground atoms by predicate, and the ground instances of each rule: each rule
#    R of every part gets a twin ``alc_bench_n(i, t, (X, ...)) :- B+.`` whose body
#    B+ is R's positive body (atoms and comparisons, no negation, no aggregate),
#    so the twin's ground atoms count the substitutions the grounder tries for R;
# 3. the compiled program, the hand-written encoding and its variants, timed with
#    the same loop (the plan length is printed to show they agree). The rewrites of
#    the compiled program that this part once timed are all in the compiler now
#    (docs/performance.md, "Planning").

COUNT = "alc_bench_n"


def atoms_by_predicate(programs: list[str], parts, horizon: int) -> dict[str, int]:
    """Ground atoms by predicate, holds/occurs split by their fluent or action."""
    control = _grounded(programs, parts, horizon)
    counts: dict[str, int] = {}
    for atom in control.symbolic_atoms:
        symbol = atom.symbol
        name = ("-" if symbol.negative else "") + symbol.name
        if symbol.name in ("holds", "occurs") and symbol.arguments and \
                symbol.arguments[0].type == clingo.SymbolType.Function:
            name += f"({symbol.arguments[0].name})"
        counts[name] = counts.get(name, 0) + 1
    return counts


def rule_instances(programs: list[str], parts, horizon: int) -> list[tuple[int, str]]:
    """(ground instances, rule text) for every rule of the programs, most first."""
    from clingo import ast

    texts: list[str] = []
    twins: list[str] = []

    def visit(statement) -> None:
        if statement.ast_type == ast.ASTType.Program:
            twins.append(str(statement))
            return
        if statement.ast_type != ast.ASTType.Rule:
            return
        index = len(texts)
        texts.append(str(statement))
        positive = [str(lit) for lit in statement.body if lit.ast_type == ast.ASTType.Literal
                    and lit.sign == ast.Sign.NoSign
                    and lit.atom.ast_type in (ast.ASTType.SymbolicAtom, ast.ASTType.Comparison)]
        variables = sorted(set(re.findall(r"(?<![\w])([A-Z_]\w*)", " ".join(positive))) - {"_"})
        body = f" :- {', '.join(positive)}." if positive else "."
        twins.append(f"{COUNT}({index}, t, ({', '.join(variables)},)){body}")

    for text in programs:
        ast.parse_string(text, visit)
    # The twin of a rule outside the step-like parts has no t: give it one.
    program, part = [], "base"
    for line in twins:
        if line.startswith("#program"):
            part = line.split()[1].split("(")[0].rstrip(".")
            program.append(line)
        elif part == "base":
            program.append(line.replace(", t, (", ", base, (", 1))
        else:
            program.append(line)
    control = _grounded(programs + ["\n".join(program)], parts, horizon)
    counts = [0] * len(texts)
    for atom in control.symbolic_atoms.by_signature(COUNT, 3):
        counts[atom.symbol.arguments[0].number] += 1
    return sorted(zip(counts, texts), key=lambda pair: -pair[0])


def _grounded(programs: list[str], parts, horizon: int) -> clingo.Control:
    control = clingo.Control(logger=lambda code, message: None)
    for text in programs:
        control.add("base", [], text)
    control.ground([("base", [])])
    for t in range(horizon + 1):
        control.ground([(part, [clingo.Number(t)]) for part in parts(t)])
    return control


# The hand-written blocks encoding with AL's representation of change in place of
# its frame axioms: falsity as -holds atoms, derived by the two uniqueness laws
# (lowered as alc lowers them, linearly), and inertia in both directions. The
# rest (one action per step, executability as integrity constraints) is kept.
_HAND_FRAME = """holds(on(B, L), t) :- occurs(put(B, L), t).
moved(B, t) :- occurs(put(B, _), t).
holds(on(B, L), t) :- holds(on(B, L), t-1), not moved(B, t), t > 0."""
_AL_NEGATION = """holds(on(B, L), t) :- occurs(put(B, L), t).
some_on(B, t) :- holds(on(B, L), t).
-holds(on(B, L), t) :- some_on(B, t), location(L), B != L, not holds(on(B, L), t).
some_under(X, t) :- holds(on(B, X), t), block(X).
-holds(on(B, X), t) :- some_under(X, t), block(B), B != X, not holds(on(B, X), t).
holds(on(B, L), t) :- holds(on(B, L), t-1), not -holds(on(B, L), t), t > 0.
-holds(on(B, L), t) :- -holds(on(B, L), t-1), not holds(on(B, L), t), t > 0."""
HAND_VARIANTS = {"blocks": {"hand, AL negation": HAND_BLOCKS.replace(_HAND_FRAME, _AL_NEGATION)}}
assert _HAND_FRAME in HAND_BLOCKS


def analyze(instance: Instance, repeat: int, sums: dict | None = None) -> None:
    """Print the sizes, ground atoms and rule instances of both sides, and the
    timings of the same loop; add each program's cpu time and counts to ``sums``."""
    compiled = compile_files(instance.domain, instance.scenario)
    parts = alc_parts(compiled)
    hand_programs = [HAND_ENCODINGS[instance.family], scenario_facts(instance.scenario)]
    alc_run = solve_incrementally(compiled.programs(), parts, arguments=PROGRAM_ARGUMENTS, stats=True)
    hand_run = solve_incrementally(hand_programs, hand_parts, stats=True)
    horizon = alc_run.length
    print(f"\n== {instance.name}: the whole run up to the first satisfiable horizon {horizon}")
    keys = ("atoms", "rules", "bodies", "vars", "constraints", "choices", "conflicts")
    print("  " + f"{'':>12}" + "".join(f"{k:>12}" for k in keys))
    for label, run in (("alc program", alc_run), ("hand", hand_run)):
        print("  " + f"{label:>12}" + "".join(f"{run.stats[k]:>12}" for k in keys))
    print("  " + f"{'alc/hand':>12}" + "".join(f"{alc_run.stats[k] / max(1, hand_run.stats[k]):>11.2f}x"
                                             for k in keys))

    for label, programs, program_parts in (("alc program", compiled.programs(), parts),
                                           ("hand", hand_programs, hand_parts)):
        atoms = atoms_by_predicate(programs, program_parts, horizon)
        top = sorted(atoms.items(), key=lambda item: -item[1])[:12]
        print(f"  ground atoms of the {label} ({sum(atoms.values())} in all), the most numerous:")
        print("    " + ", ".join(f"{name} {count}" for name, count in top))
        instances_ = rule_instances(programs, program_parts, horizon)
        total = sum(count for count, _ in instances_)
        print(f"  ground rule instances of the {label} ({total} in all), the rules with most:")
        for count, text in instances_[:10]:
            print(f"    {count:>7}  {count / max(1, total):5.1%}  {text}")

    print(f"  the alc program and the hand-written encodings, solved by the same loop (median of {repeat}):")
    print(f"    {'program':<27}{'wall s':>9}{'cpu s':>9}{'cpu vs':>8}{'rules':>9}{'atoms':>9}{'vars':>8}"
          f"{'constr':>8}{'choices':>9}{'conflicts':>10}{'length':>7}")
    base = None

    def row(name: str, runs: list[Run]) -> None:
        nonlocal base
        seconds = statistics.median(r.seconds for r in runs)
        cpu = statistics.median(r.cpu for r in runs)
        base = base or cpu
        stats = runs[0].stats
        if sums is not None:
            total = sums.setdefault(name, {"instances": 0, "cpu": 0.0, "conflicts": 0, "vars": 0,
                                           "constraints": 0, "rules": 0})
            total["instances"] += 1
            total["cpu"] += cpu
            for key in ("conflicts", "vars", "constraints", "rules"):
                total[key] += stats[key]
        print(f"    {name:<27}{seconds:>9.4f}{cpu:>9.4f}{cpu / base:>7.2f}x{stats['rules']:>9}"
              f"{stats['atoms']:>9}{stats['vars']:>8}{stats['constraints']:>8}{stats['choices']:>9}"
              f"{stats['conflicts']:>10}{str(runs[0].length):>7}")
        sys.stdout.flush()

    row("as compiled", [solve_incrementally(compiled.programs(), parts, arguments=PROGRAM_ARGUMENTS,
                                            stats=True)
                        for _ in range(repeat)])
    row("hand-written", [solve_incrementally(hand_programs, hand_parts, stats=True)
                         for _ in range(repeat)])
    for name, encoding in HAND_VARIANTS.get(instance.family, {}).items():
        row(name, [solve_incrementally([encoding, hand_programs[1]], hand_parts, stats=True)
                   for _ in range(repeat)])
    if instance.family in HAND_VARIANTS:
        print("      hand, AL negation: the hand-written encoding with AL's -holds atoms (the uniqueness"
              " laws as alc lowers them) and inertia both ways instead of its frame axioms")


def print_sums(sums: dict, family: str) -> None:
    if not sums:
        return
    count = next(iter(sums.values()))["instances"]
    base = sums["as compiled"]
    print(f"\n== sum over the {count} {family} instances analysed (cpu: the sum of the medians)")
    print(f"    {'program':<27}{'cpu s':>9}{'vs as is':>9}{'conflicts':>11}{'vs':>7}{'vars':>9}{'vs':>7}"
          f"{'constr':>8}{'rules':>9}")
    for name, total in sums.items():
        if total["instances"] != count:
            continue
        print(f"    {name:<27}{total['cpu']:>9.3f}{total['cpu'] / base['cpu']:>8.2f}x"
              f"{total['conflicts']:>11}{total['conflicts'] / max(1, base['conflicts']):>6.2f}x"
              f"{total['vars']:>9}{total['vars'] / base['vars']:>6.2f}x{total['constraints']:>8}{total['rules']:>9}")


# --- main ---------------------------------------------------------------------------------------

def main(argv: list[str] | None = None) -> int:
    options = harness.options(__doc__.split("\n\n")[0])
    options.add_argument("--generated", type=int, nargs=2, metavar=("BLOCKS", "SEED"), action="append",
                         help="a generated blocks instance, repeatable (default: "
                              + ", ".join(f"{b} {s}" for b, s in GENERATED_BLOCKS) + ")")
    options.add_argument("--no-generated", action="store_true", help="leave the generated instances out")
    options.add_argument("--only", help="run only the instances whose name holds this text")
    options.add_argument("--analyze", action="store_true",
                         help="also print grounding sizes, ground rule instances by rule, and the"
                              " hand-written variants")
    args = options.parse_args(argv)
    repeat = args.repeat or (1 if args.quick else 5)
    with harness.reporting("bench_plan", args, clingo) as out:
        print(f"{repeat} run(s) per instance; at most {MAX_STEPS} steps")
        with tempfile.TemporaryDirectory(prefix="alc-bench-") as folder:
            generated = [] if args.no_generated else [tuple(g) for g in args.generated or GENERATED_BLOCKS]
            chosen = instances(Path(folder), args.quick, generated)
            if args.only:
                chosen = [i for i in chosen if args.only in i.name]
            warm_up(chosen[0])
            rows = []
            for instance in chosen:
                row = measure(instance, repeat)
                report(row)
                rows.append(row)
            if args.analyze:
                sums: dict[str, dict] = {}
                for instance in chosen:
                    analyze(instance, repeat, sums.setdefault(instance.family, {}))
                for family, family_sums in sums.items():
                    print_sums(family_sums, family)
        worst = max(rows, key=lambda r: r["ratio"])
        print(f"worst ratio alc/hand: {worst['ratio']:.2f}x wall ({worst['name']}); target within {TARGET_RATIO}x: "
              f"{'met' if worst['ratio'] <= TARGET_RATIO else 'NOT met'}")
        target = f"alc plan() within {TARGET_RATIO}x of hand-written ASP"
        for row in rows:
            out.figure(target, f"{row['name']}, alc / hand-written", row["ratio"], "x", TARGET_RATIO)
            out.figure(target, f"{row['name']}, cold alc / hand-written", row["cold"] / row["hand"], "x",
                       TARGET_RATIO)
        out.details["instances"] = [{k: v for k, v in row.items() if not k.endswith("_plan")} for row in rows]
    return 0


if __name__ == "__main__":
    sys.exit(main())
