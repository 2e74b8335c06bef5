"""Belief state size with and without relevance, and Bayesian update throughput.

    python -m bench.bench_belief            # 10, 100 and 1,000 areas; 10^5 updates
    python -m bench.bench_belief --quick    # 10 and 100 areas; 10^4 updates

``restaurant(n)`` scales domains/restaurant/restaurant.al to ``n`` areas: its
objects and its map are replaced, everything else (sorts, fluents, actions, laws,
defaults) is kept. Rooms hold two areas each (the first two are ``dining`` and
``kitchen``, which laws name), a door joins consecutive rooms, and there are n/2
tables, n/4 chairs, n/4 dishes and n/4 people, the proportions of the original
(which ``restaurant(4)`` reproduces). The robot is at a1 holding ds1; everything
else stands in a seeded random area; every door is closed.

Size: for move(rob1, a2), the runtime's belief (runtime.instantiate over the
transition's relevant fluents, read with runtime.from_states) against a belief
over every ground fluent of the domain, grouped the same way (one categorical
variable per key of a functional fluent, a Bernoulli per other basic atom),
counted from the signature. At 10 and 100 areas the relevant part is also read
with runtime.from_history, grounding the full transition program, and the two
must agree; at 1,000 areas that program is too large to ground (the uniqueness
constraint over places alone has things x places^2, about 3e9, instances).

Throughput: Bayes' rule applied by runtime.Belief.update (numpy, one batch)
against a plain Python loop doing Eq. 9 (and its categorical analogue)
observation by observation, in the same run, on the same observations; the two
posteriors must agree to 1e-9.
"""

from __future__ import annotations

import random
import re
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from bench import harness

ROOT = Path(__file__).resolve().parent.parent
RESTAURANT = ROOT / "domains" / "restaurant" / "restaurant.al"
MAP_SORTS = ("robot", "person", "room", "floor", "area", "door", "table", "chair", "dish")
_OBJECT_LINE = re.compile(r"^\s*[a-z][\w, ]*:\s*(?P<sort>\w+)\s*\.\s*(%.*)?$")
_MAP_FACT = re.compile(r"^\s*(connected|belongs)\(\s*[a-z]\w*\s*,\s*[a-z]\w*\s*\)\s*\.\s*(%.*)?$")


def rooms(n: int) -> list[str]:
    return ["dining", "kitchen"] + [f"room{i}" for i in range(3, (n + 1) // 2 + 1)]


def restaurant(n: int, seed: int = 1) -> tuple[str, str, list[str]]:
    """The domain text scaled to ``n`` areas, a scenario for it, and the scenario's
    initial state as true basic atoms."""
    areas = [f"a{i}" for i in range(1, n + 1)]
    room_names = rooms(n)
    doors = [f"d{2 * i}" for i in range(1, len(room_names))]
    objects = {"robot": ["rob1"], "person": _names("p", n // 4), "room": room_names, "floor": ["f1"],
               "area": areas, "door": doors, "table": _names("t", n // 2), "chair": _names("c", n // 4),
               "dish": _names("ds", n // 4)}
    facts = []
    for i, room in enumerate(room_names):
        inside = areas[2 * i:2 * i + 2]
        facts += [f"belongs({a}, {room})." for a in inside] + [f"belongs({room}, f1)."]
        if len(inside) == 2:
            facts.append(f"connected({inside[0]}, {inside[1]}).")
    for i, door in enumerate(doors):
        facts += [f"connected({areas[2 * i + 1]}, {door}).", f"connected({door}, {areas[2 * i + 2]})."]
    lines, placed, in_laws = [], False, False
    for line in RESTAURANT.read_text(encoding="utf-8").splitlines():
        in_laws = in_laws or line.strip() == "laws"
        match = _OBJECT_LINE.match(line)
        if match and match["sort"] in MAP_SORTS and not in_laws:
            continue
        if in_laws and _MAP_FACT.match(line):
            if not placed:
                lines += [f"  {fact}" for fact in facts]
                placed = True
            continue
        lines.append(line)
        if line.strip() == "objects":
            lines += [f"  {', '.join(names)} : {sort}." for sort, names in objects.items() if names]
    if not placed:
        raise ValueError(f"{RESTAURANT} has no ground connected/belongs facts to replace")
    rng = random.Random(seed)
    state = ["has_location(rob1, a1)", "in_hand(rob1, ds1)"]
    for sort in ("table", "chair", "person", "dish"):
        state += [f"has_location({o}, {rng.choice(areas)})" for o in objects[sort] if o != "ds1"]
    scenario = "initially\n" + "".join(f"  {atom}.\n" for atom in state)
    scenario += "".join(f"  -is_open({d}).\n  -locked({d}).\n" for d in doors)
    return "\n".join(lines) + "\n", scenario, [a.replace(" ", "") for a in state]


def _names(prefix: str, count: int) -> list[str]:
    return [f"{prefix}{i}" for i in range(1, max(1, count) + 1)]


def compile_artifact(n: int, folder: Path) -> tuple[object, Path]:
    """Compile the scaled domain and its scenario into ``folder`` as ``alc compile`` does."""
    from alc.pipeline import compile_files

    domain_text, scenario_text, _ = restaurant(n)
    (folder / f"restaurant{n}.al").write_text(domain_text, encoding="utf-8")
    (folder / f"scene{n}.al").write_text(scenario_text, encoding="utf-8")
    compiled = compile_files(folder / f"restaurant{n}.al", folder / f"scene{n}.al")
    (folder / f"restaurant{n}.lp").write_text(compiled.domain.text, encoding="utf-8")
    (folder / f"scene{n}.lp").write_text(compiled.scenario.text, encoding="utf-8")
    manifest = folder / f"restaurant{n}.json"
    manifest.write_text(compiled.manifest_text(), encoding="utf-8")
    return compiled, manifest


def full_sizes(compiled) -> tuple[int, int]:
    """Every ground fluent of the domain, and the probabilities a belief over all
    of them would keep, grouped as runtime.instantiate groups relevant ones."""
    from alc.schema import uniqueness

    sig = compiled.model.signature
    groups: dict[str, list] = {}
    for unique in uniqueness(compiled.model):
        groups.setdefault(unique.fluent, []).append(unique)
    atoms = probabilities = 0
    for fluent in sig.fluents():
        sizes = [len(sig.members(sort)) for sort in fluent.args]
        count = int(np.prod(sizes)) if sizes else 1
        atoms += count
        if fluent.kind != "basic":
            continue
        values = set(sig.members(fluent.args[-1])) if fluent.args else set()
        keys = int(np.prod(sizes[:-1])) if sizes else 1
        taken = 0
        for unique in sorted(groups.get(fluent.name, []), key=lambda u: -len(sig.members(u.values))):
            group_values = values & set(sig.members(unique.values))
            values -= group_values
            probabilities += keys * (len(group_values) + 1)
            taken += keys * len(group_values)
        probabilities += count - taken
    return atoms, probabilities


def measure_size(n: int, folder: Path, check_history: bool) -> dict:
    from alc import runtime

    compiled, path = compile_artifact(n, folder)
    manifest = runtime.load(path)
    _, _, state = restaurant(n)
    after = ["has_location(rob1,a2)" if a == "has_location(rob1,a1)" else a for a in state]
    started = time.perf_counter()
    transition = runtime.from_states(manifest, state, ["move(rob1,a2)"], after)
    seconds = time.perf_counter() - started
    history_seconds = None
    if check_history:
        started = time.perf_counter()
        [history] = runtime.from_history(manifest, [("move(rob1,a2)", 0)])
        history_seconds = time.perf_counter() - started
        assert history.objects == transition.objects and history.fluents == transition.fluents, \
            (sorted(history.objects), sorted(transition.objects))
    belief = runtime.instantiate(manifest.schema("move"), transition)
    atoms, probabilities = full_sizes(compiled)
    return {"areas": n, "objects": len(compiled.model.signature.constants),
            "relevant_objects": sorted(transition.objects), "relevant_fluents": len(transition.fluents),
            "relevant_probabilities": belief.size, "all_fluents": atoms, "all_probabilities": probabilities,
            "ratio": probabilities / belief.size, "from_states_seconds": seconds,
            "from_history_seconds": history_seconds}


# --- throughput ----------------------------------------------------------------------

def python_bernoulli(p: float, hit: float, false_alarm: float, seen: list[bool]) -> float:
    """Eq. 9, one observation at a time."""
    for s in seen:
        lt, lf = (hit, false_alarm) if s else (1 - hit, 1 - false_alarm)
        p = lt * p / (lt * p + lf * (1 - p))
    return p


def python_categorical(dist: list[float], hit: float, false_alarm: float, observed: list[int],
                       seen: list[bool]) -> list[float]:
    """The categorical analogue of Eq. 9, one observation at a time: the observed
    category's probability times its likelihood ratio, then normalised."""
    dist = list(dist)
    seen_ratio, unseen_ratio = hit / false_alarm, (1 - hit) / (1 - false_alarm)
    for c, s in zip(observed, seen):
        dist[c] *= seen_ratio if s else unseen_ratio
        total = sum(dist)
        dist = [v / total for v in dist]
    return dist


def python_sweep(p: list[float], hit: list[float], false_alarm: list[float], seen: list[bool],
                 q: list[list[float]], q_hit: list[float], q_false: list[float],
                 observed: list[int], q_seen: list[bool]) -> tuple[list[float], list[list[float]]]:
    """One observation of every variable: Eq. 9 for each Bernoulli, and the
    categorical analogue (likelihood times prior, normalised) for each categorical."""
    p = list(p)
    for i, s in enumerate(seen):
        lt, lf = (hit[i], false_alarm[i]) if s else (1 - hit[i], 1 - false_alarm[i])
        p[i] = lt * p[i] / (lt * p[i] + lf * (1 - p[i]))
    out = []
    for j, dist in enumerate(q):
        h, f = q_hit[j], q_false[j]
        lu, lo = (h, f) if q_seen[j] else (1 - h, 1 - f)
        weighted = [v * (lu if k == observed[j] else lo) for k, v in enumerate(dist)]
        total = sum(weighted)
        out.append([w / total for w in weighted])
    return p, out


def _best(function, runs: int = 5) -> tuple[float, object]:
    """The fastest of ``runs`` calls (as timeit does: the others were disturbed), and a result."""
    best, result = float("inf"), None
    for _ in range(runs):
        started = time.perf_counter()
        result = function()
        best = min(best, time.perf_counter() - started)
    return best, result


def _rate(function, repeat: int) -> float:
    seconds, _ = _best(lambda: [function() for _ in range(repeat)])
    return repeat / seconds


def measure_throughput(belief, updates: int, seed: int = 2) -> dict:
    """Updates per second, numpy (``Belief.batch`` then ``Belief.update``: all the
    likelihood arithmetic) against the Python loop, for a stream of observations of
    one Bernoulli variable, of one categorical variable, and for sweeps over the
    whole schema; and the latency of one ``Belief.observe`` call."""
    rng = np.random.default_rng(seed)
    none = np.array([], dtype=np.intp)
    out = {}
    atom = belief.atoms[0]
    _, i = belief.position(atom)
    seen = rng.random(updates) < 0.7
    positions = np.full(updates, i, dtype=np.intp)
    numpy_seconds, fast = _best(lambda: belief.update(belief.batch(positions, seen, none, none)).probability(atom))
    flags = seen.tolist()
    prior, hit, false_alarm = float(belief.p[i]), float(belief.hit[i]), float(belief.false_alarm[i])
    python_seconds, slow = _best(lambda: python_bernoulli(prior, hit, false_alarm, flags))
    assert abs(fast - slow) < 1e-9, (fast, slow)
    out["one_bernoulli"] = _ratio(updates / numpy_seconds, updates / python_seconds)
    key = belief.keys[0]
    j = belief.keys.index(key)
    start, end = int(belief.starts[j]), belief._end(j)
    choices = rng.integers(0, end - start - 1, updates)
    cat_seen = rng.random(updates) < 0.5
    numpy_seconds, fast_q = _best(lambda: belief.update(belief.batch(none, none, start + choices, cat_seen)).q[start:end])
    prior_q = belief.q[start:end].tolist()
    hit, false_alarm = float(belief.segment_hit[j]), float(belief.segment_false_alarm[j])
    observed, observed_seen = choices.tolist(), cat_seen.tolist()
    python_seconds, dist = _best(lambda: python_categorical(prior_q, hit, false_alarm, observed, observed_seen))
    assert np.allclose(fast_q, dist, atol=1e-9)
    out["one_categorical"] = _ratio(updates / numpy_seconds, updates / python_seconds)
    out["whole_schema"] = _sweep(belief, rng, max(100, updates // 10))
    calls = max(1, updates // 10)
    seconds, _ = _best(lambda: [belief.observe(atom, True) for _ in range(calls)])
    out["observe_call_microseconds"] = seconds / calls * 1e6
    return out


def _sweep(belief, rng, repeat: int) -> dict:
    """One observation of every variable per sweep; updates = variables x sweeps."""
    starts = list(belief.starts) + [belief.q.size]
    categorical = len(belief.keys)
    seen = rng.random(len(belief.atoms)) < 0.7
    observed = [int(rng.integers(0, starts[j + 1] - starts[j] - 1)) for j in range(categorical)]
    q_seen = rng.random(categorical) < 0.5
    b_positions = np.arange(len(belief.atoms), dtype=np.intp)
    c_positions = np.array([starts[j] + observed[j] for j in range(categorical)], dtype=np.intp)
    variables = len(belief.atoms) + categorical
    p, hit, fa = belief.p.tolist(), belief.hit.tolist(), belief.false_alarm.tolist()
    q = [belief.q[starts[j]:starts[j + 1]].tolist() for j in range(categorical)]
    qh, qf = belief.segment_hit.tolist(), belief.segment_false_alarm.tolist()
    flags, q_flags = seen.tolist(), q_seen.tolist()

    def fast():
        return belief.update(belief.batch(b_positions, seen, c_positions, q_seen))

    def slow():
        return python_sweep(p, hit, fa, flags, q, qh, qf, observed, q_flags)

    slow_p, slow_q = slow()
    assert np.allclose(fast().p, slow_p, atol=1e-9)
    assert np.allclose(fast().q, np.concatenate(slow_q) if slow_q else [], atol=1e-9)
    return {"variables": variables, "probabilities": belief.size,
            **_ratio(_rate(fast, repeat) * variables, _rate(slow, repeat) * variables)}


def break_even(sizes=(4, 16, 64, 256, 1024, 4096)) -> list[dict]:
    """Whole-schema sweeps over synthetic beliefs of growing size (half Bernoulli,
    half categorical over 4 values): where numpy starts to pay."""
    rows = []
    for size in sizes:
        belief = synthetic_belief(size // 2, size - size // 2, 4)
        rows.append(_sweep(belief, np.random.default_rng(size), max(20, 20_000 // size)))
    return rows


def _ratio(numpy_rate: float, python_rate: float) -> dict:
    return {"numpy_per_second": numpy_rate, "python_per_second": python_rate,
            "ratio": numpy_rate / python_rate}


def synthetic_belief(bernoulli: int, categorical: int, categories: int):
    """A belief of the given shape (for the sweep over a whole-domain state)."""
    from types import MappingProxyType

    from alc.runtime.belief import BERN, CAT, Belief

    atoms = tuple(f"b({i})" for i in range(bernoulli))
    keys = tuple(f"c({j})@v" for j in range(categorical))
    cats = tuple(x for j in range(categorical) for x in [*(f"c({j},{k})" for k in range(categories)), None])
    width = categories + 1
    index = {a: (BERN, i) for i, a in enumerate(atoms)}
    index.update({c: (CAT, k) for k, c in enumerate(cats) if c is not None})
    p = np.full(bernoulli, 0.5)
    q = np.full(categorical * width, 1 / width)
    return Belief("synthetic", 0, 0.8, atoms, p, np.full(bernoulli, 0.9), np.full(bernoulli, 0.1),
                  np.full(bernoulli, np.nan), keys, cats, q, np.arange(categorical, dtype=np.intp) * width,
                  np.repeat(np.arange(categorical, dtype=np.intp), width), np.full(categorical, 0.9),
                  np.full(categorical, 0.1), np.full(categorical, -1, dtype=np.intp), p, q,
                  MappingProxyType(index))


def main(argv=None) -> int:
    parser = harness.options(__doc__.split("\n\n")[0])
    args = parser.parse_args(argv)
    with harness.reporting("bench_belief", args, np) as out:
        report = _run(args)
        largest = report["sizes"][-1]
        out.figure("the relevant belief does not grow with the domain (no target)",
                   f"probabilities, relevant, {largest['areas']} areas", largest["relevant_probabilities"], "")
        out.details.update(report)
    return 0


def _run(args) -> dict:
    from alc import runtime

    scales = (10, 100) if args.quick else (10, 100, 1000)
    updates = 10_000 if args.quick else 100_000
    report = {"sizes": [], "throughput": {}}
    with tempfile.TemporaryDirectory() as folder:
        for n in scales:
            report["sizes"].append(measure_size(n, Path(folder), check_history=n <= 100))
        _, path = compile_artifact(10, Path(folder))
        manifest = runtime.load(path)
        [transition] = runtime.from_history(manifest, [("move(rob1,a2)", 0)])
        belief = runtime.instantiate(manifest.schema("move"), transition).predict()
        report["throughput"] = measure_throughput(belief, updates)
    report["break_even"] = break_even()
    print("areas  objects  relevant objects  relevant fluents  belief (relevant)  all fluents  belief (all)"
          "      ratio  from_states  from_history")
    for row in report["sizes"]:
        history = f"{row['from_history_seconds']:.2f}s" if row["from_history_seconds"] is not None else "-"
        print(f"{row['areas']:>5}  {row['objects']:>7}  {len(row['relevant_objects']):>16}  "
              f"{row['relevant_fluents']:>16}  {row['relevant_probabilities']:>17}  {row['all_fluents']:>11}  "
              f"{row['all_probabilities']:>12}  {row['ratio']:>9.0f}  {row['from_states_seconds']:>10.2f}s"
              f"  {history:>12}")
    print("relevant objects at every scale:", ", ".join(report["sizes"][-1]["relevant_objects"]))
    for name, row in report["throughput"].items():
        if isinstance(row, dict):
            print(f"{name:>20}: numpy {row['numpy_per_second']:>12,.0f}/s  python {row['python_per_second']:>12,.0f}/s"
                  f"  ratio {row['ratio']:.2f}" + (f"  ({row['variables']} variables)" if "variables" in row else ""))
        else:
            print(f"{name:>20}: {row:.1f} us")
    print("whole-schema sweep by size (variables: numpy / python updates per second):")
    for row in report["break_even"]:
        print(f"  {row['variables']:>5}: {row['numpy_per_second']:>12,.0f} / {row['python_per_second']:>12,.0f}"
              f"  ratio {row['ratio']:.2f}")
    return report


if __name__ == "__main__":
    sys.exit(main())
