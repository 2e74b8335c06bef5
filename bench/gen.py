"""Generated inputs for the benchmarks: a large AL system description, and
blocks-world instances of any size.

``domain(n_laws)`` writes a system description of exactly ``n_laws`` statements in
its ``laws`` section. It is built from modules of about 50 laws; each module has
its own sorts (one of them a subsort), objects, statics, basic and defined
fluents, agent and exogenous actions, and a realistic mix of statements over
them: static facts and rules, causal laws (with and without conditions, with
constants and arithmetic), state constraints (uniqueness, ramifications, defined
fluents) and executability conditions (single and concurrent). Every module
shares the sort ``worker`` (objects r1, r2, r3) and the integer range ``level``. The text is the same
for the same arguments (a seeded generator), and it compiles without a
diagnostic.

``blocks_scenario(n_blocks, seed)`` writes a blocks-world scenario for
domains/blocks/blocks.al: random initial towers and a random complete goal.

Run ``python -m bench.gen laws 10000 > big.al`` or ``python -m bench.gen blocks
10 3 > b10.al`` to look at one.
"""

from __future__ import annotations

import random
import sys

# The mix of the laws section, by kind of statement (fractions of n_laws).
MIX = {"static": 0.25, "causal": 0.35, "constraint": 0.20, "impossible": 0.20}
MODULE_LAWS = 50
ITEMS, BOXES, SPOTS, AGENTS, LEVELS = 4, 2, 6, 3, 10


def _module_signature(m: int) -> dict[str, list[str]]:
    p = f"m{m}_"
    items = [f"i{m}_{k}" for k in range(1, ITEMS + 1)]
    boxes = [f"x{m}_{k}" for k in range(1, BOXES + 1)]
    spots = [f"s{m}_{k}" for k in range(1, SPOTS + 1)]
    return {
        "sorts": [f"  {p}item, {p}spot :: thing.", f"  {p}box :: {p}item."],
        "objects": [f"  {', '.join(items)} : {p}item.", f"  {', '.join(boxes)} : {p}box.",
                    f"  {', '.join(spots)} : {p}spot."],
        "statics": [f"  {p}link({p}spot, {p}spot).", f"  {p}fits({p}item, {p}spot).",
                    f"  {p}heavy({p}item)."],
        "fluents": [f"  basic {p}at({p}item, {p}spot).", f"  basic {p}held(worker, {p}item).",
                    f"  basic {p}lit({p}spot).", f"  basic {p}ok({p}item).",
                    f"  basic {p}level({p}item, level).", f"  basic {p}sealed({p}box).",
                    f"  defined {p}near({p}item, {p}spot).", f"  defined {p}busy({p}spot).",
                    f"  defined {p}ready(worker)."],
        "actions": [f"  agent {p}move(worker, {p}item, {p}spot).", f"  agent {p}grab(worker, {p}item).",
                    f"  agent {p}drop(worker, {p}item).", f"  agent {p}switch(worker, {p}spot).",
                    f"  agent {p}raise({p}item).", f"  agent {p}seal(worker, {p}box).",
                    f"  exogenous {p}break({p}item)."],
        "items": items, "boxes": boxes, "spots": spots,
    }


def _templates(m: int, names: dict[str, list[str]], rng: random.Random) -> dict[str, list]:
    """Statement makers of each kind for module m (each a function of nothing)."""
    p = f"m{m}_"
    item = lambda: rng.choice(names["items"])    # noqa: E731
    spot = lambda: rng.choice(names["spots"])    # noqa: E731
    box = lambda: rng.choice(names["boxes"])     # noqa: E731
    worker = lambda: f"r{rng.randint(1, AGENTS)}"  # noqa: E731
    return {
        "static": [
            lambda: f"{p}link({spot()}, {spot()}).",
            lambda: f"{p}fits({item()}, {spot()}).",
            lambda: f"{p}fits({box()}, {spot()}).",
            lambda: f"{p}heavy({item()}).",
            lambda: f"{p}link(X, Y) if {p}link(Y, X).",
            lambda: f"{p}fits(B, S) if {p}fits(I, S), {p}heavy(I), {p}box(B).",
        ],
        "causal": [
            lambda: f"{p}move(A, I, S) causes {p}at(I, S).",
            lambda: f"{p}move(A, I, S) causes {p}lit(S) if {p}ok(I).",
            lambda: f"{p}move(A, I, S2) causes -{p}lit(S1) if {p}at(I, S1), {p}link(S1, S2).",
            lambda: f"{p}move(A, {item()}, S) causes {p}lit(S) if -{p}busy(S).",
            lambda: f"{p}grab(A, I) causes {p}held(A, I).",
            lambda: f"{p}grab(A, I) causes -{p}ok(I) if {p}heavy(I), -{p}ready(A).",
            lambda: f"{p}drop(A, I) causes -{p}held(A, I).",
            lambda: f"{p}switch(A, S) causes {p}lit(S) if -{p}lit(S).",
            lambda: f"{p}switch(A, S) causes -{p}lit(S) if {p}lit(S).",
            lambda: f"{p}switch({worker()}, {spot()}) causes {p}ok(I) if {p}at(I, {spot()}).",
            lambda: f"{p}raise(I) causes {p}level(I, L + 1) if {p}level(I, L), L < {LEVELS - 1}.",
            lambda: f"{p}seal(A, B) causes {p}sealed(B) if {p}held(A, B).",
            lambda: f"{p}break(I) causes -{p}ok(I).",
            lambda: f"{p}break(I) causes {p}level(I, 0).",
        ],
        "constraint": [
            lambda: f"-{p}at(I, S2) if {p}at(I, S1), S1 != S2.",
            lambda: f"-{p}level(I, L2) if {p}level(I, L1), L1 != L2.",
            lambda: f"-{p}held(A, I2) if {p}held(A, I1), I1 != I2.",
            lambda: f"{p}near(I, S2) if {p}at(I, S1), {p}link(S1, S2).",
            lambda: f"{p}busy(S) if {p}at(I, S), {p}ok(I).",
            lambda: f"{p}ready(A) if -{p}held(A, {item()}), -{p}held(A, {box()}).",
            lambda: f"-{p}ok(I) if {p}at(I, S), -{p}fits(I, S), {p}heavy(I).",
            lambda: f"{p}lit(S) if {p}busy(S), {p}fits(I, S), {p}sealed(I).",
        ],
        "impossible": [
            lambda: f"impossible {p}move(A, I, S) if {p}at(I, S).",
            lambda: f"impossible {p}move(A, I, S) if -{p}near(I, S).",
            lambda: f"impossible {p}move(A, I, S) if {p}held(B, I), A != B.",
            lambda: f"impossible {p}grab(A, I) if {p}held(A, I).",
            lambda: f"impossible {p}grab(A, I) if {p}held(B, I).",
            lambda: f"impossible {p}drop(A, I) if -{p}held(A, I).",
            lambda: f"impossible {p}switch(A, S) if {p}busy(S), {p}lit(S).",
            lambda: f"impossible {p}grab(A, I), {p}drop(A, I).",
            lambda: f"impossible {p}raise(I) if {p}level(I, {LEVELS - 1}).",
            lambda: f"impossible {p}seal(A, B) if {p}sealed(B).",
            lambda: f"impossible {p}move(A, I, S) if -{p}ready(A), {p}heavy(I).",
        ],
    }


def _kinds(n_laws: int, rng: random.Random) -> list[str]:
    """Exactly n_laws kinds in the proportions of MIX, shuffled."""
    counts = {kind: int(n_laws * share) for kind, share in MIX.items()}
    counts["causal"] += n_laws - sum(counts.values())
    kinds = [kind for kind, count in counts.items() for _ in range(count)]
    rng.shuffle(kinds)
    return kinds


def domain(n_laws: int, seed: int = 0) -> str:
    """An AL system description with exactly ``n_laws`` statements under ``laws``."""
    rng = random.Random(seed)
    modules = max(1, round(n_laws / MODULE_LAWS))
    signatures = [_module_signature(m) for m in range(modules)]
    templates = [_templates(m, signatures[m], rng) for m in range(modules)]
    laws = []
    for index, kind in enumerate(_kinds(n_laws, rng)):
        module = index % modules
        laws.append("  " + rng.choice(templates[module][kind])())
    sections = {
        "sorts": ["  thing.", "  worker.", f"  level = 0..{LEVELS - 1}."],
        "objects": [f"  {', '.join(f'r{k}' for k in range(1, AGENTS + 1))} : worker."],
        "statics": [], "fluents": [], "actions": [],
    }
    for signature in signatures:
        for name in sections:
            sections[name].extend(signature[name])
    out = [f"% A generated AL system description: {n_laws} laws in {modules} modules (seed {seed}).",
           "% Written by bench/gen.py; see its docstring.", ""]
    for name, lines in sections.items():
        out += [name, *lines, ""]
    out += ["laws", *laws, ""]
    return "\n".join(out)


def count_laws(text: str) -> int:
    """The statements of the laws section (one a line, as ``domain`` writes them)."""
    return len(text.split("\nlaws\n", 1)[1].strip().splitlines())


# --- blocks world -----------------------------------------------------------------

def random_towers(blocks: list[str], rng: random.Random) -> list[list[str]]:
    """A random arrangement of the blocks in towers (each listed bottom first)."""
    order = blocks[:]
    rng.shuffle(order)
    towers: list[list[str]] = []
    for block in order:
        if towers and rng.random() < 0.6:
            rng.choice(towers).append(block)
        else:
            towers.append([block])
    return towers


def on_facts(towers: list[list[str]]) -> list[tuple[str, str]]:
    facts = []
    for tower in towers:
        below = "tab"
        for block in tower:
            facts.append((block, below))
            below = block
    return facts


def blocks_instance(n_blocks: int, seed: int) -> tuple[list[str], list[tuple[str, str]], list[tuple[str, str]]]:
    """The blocks, initial on-facts and goal on-facts of a random instance."""
    rng = random.Random(seed)
    blocks = [f"b{k}" for k in range(1, n_blocks + 1)]
    initial = on_facts(random_towers(blocks, rng))
    goal = on_facts(random_towers(blocks, rng))
    return blocks, initial, goal


def blocks_scenario(n_blocks: int, seed: int) -> str:
    blocks, initial, goal = blocks_instance(n_blocks, seed)
    lines = [f"% A generated blocks-world instance: {n_blocks} blocks, seed {seed} (bench/gen.py).",
             "", "objects", f"  {', '.join(blocks)} : block.", "", "initially"]
    lines += [f"  on({b}, {l})." for b, l in initial]
    lines += ["", "goal", "  " + ", ".join(f"on({b}, {l})" for b, l in goal) + ".", ""]
    return "\n".join(lines)


def main(argv: list[str]) -> int:
    if len(argv) >= 2 and argv[0] == "laws":
        sys.stdout.write(domain(int(argv[1]), int(argv[2]) if len(argv) > 2 else 0))
        return 0
    if len(argv) == 3 and argv[0] == "blocks":
        sys.stdout.write(blocks_scenario(int(argv[1]), int(argv[2])))
        return 0
    print("usage: python -m bench.gen laws N [SEED] | blocks N SEED", file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
