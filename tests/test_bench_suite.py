"""The planning suite (bench/bench_suite.py): on reduced instances of each of
its domains, alc's plan() and the hand-written encoding both find the shortest
plan length that the breadth-first search finds, and plans the search's model
accepts; the scenario files are the ones bench/suite/generate.py writes."""

from __future__ import annotations

from pathlib import Path

import pytest

from bench import bench_suite
from bench.suite import bfs, generate, scenario

ROOT = Path(__file__).resolve().parent.parent

REDUCED = {
    "gripper": lambda: generate.gripper(2),
    "miconic": lambda: generate.miconic(4, 3, 1),
    "hanoi": lambda: generate.hanoi(3, 3),
    "sokoban": lambda: generate.sokoban("""
######
#.   #
# $@ #
#    #
######
"""),
    "visit": lambda: generate.visit("""
#####
#x.x#
#.@.#
#x..#
#####
"""),
    "jugs": lambda: generate.jugs((3, 5), {2: 4}),
}
# The breadth-first search's lengths of the reduced instances, worked out by hand:
# gripper 3n-1 for n = 2 balls; hanoi 2^3-1; the jugs fill 5, pour into 3, empty 3,
# pour 2 into 3, fill 5, pour 1 into 3 (Die Hard's 4 litres).
KNOWN = {"gripper": 5, "hanoi": 7, "jugs": 6}


@pytest.mark.parametrize("domain", sorted(REDUCED))
def test_both_sides_find_the_breadth_first_length(domain, tmp_path):
    path = tmp_path / f"{domain}_reduced.al"
    path.write_text(REDUCED[domain](), encoding="utf-8")
    instance = bench_suite.Instance(f"{domain}_reduced", domain, path)
    _, alc = bench_suite.run_alc(instance)
    hand, _ = bench_suite.run_hand(bench_suite.hand_programs(instance))
    length, _ = bench_suite.check(instance, alc, hand)   # SystemExit if they differ
    assert alc.length == hand.length == length > 0
    if domain in KNOWN:
        assert length == KNOWN[domain]
    assert len(alc.plan) == len(hand.plan) == length


def test_a_plan_the_model_refutes_is_caught(tmp_path):
    data = scenario.read(_written(tmp_path, "gripper", generate.gripper(2)))
    good = ["pick(b1,left)", "pick(b2,right)", "move(roomb)", "drop(b1,left)", "drop(b2,right)"]
    assert bfs.replay("gripper", data, good)
    assert not bfs.replay("gripper", data, good[:-1])                       # goal not reached
    assert not bfs.replay("gripper", data, ["pick(b1,left)", "pick(b2,left)"] + good[2:])  # left is busy


def test_scenario_files_are_what_generate_writes():
    for name, (domain, make) in generate.INSTANCES.items():
        assert generate.path(name).read_text(encoding="utf-8") == make(), f"{name}: run bench/suite/generate.py"
    assert len(generate.INSTANCES) >= 12 and len({d for d, _ in generate.INSTANCES.values()}) >= 6


def test_hand_facts_follow_the_scenario(tmp_path):
    facts = scenario.facts(scenario.read(_written(tmp_path, "jugs", generate.jugs((3, 5), {2: 4}))))
    for fact in ("jug(j1).", "cap(j2,5).", "init(water(j1,0)).", "goal(water(j2,4))."):
        assert fact in facts.split("\n")


def _written(folder: Path, domain: str, text: str) -> Path:
    path = folder / f"{domain}.al"
    path.write_text(text, encoding="utf-8")
    return path
