"""The blocks-world domain (domains/blocks/) against an independent oracle.

Each instance is written twice: as an AL scenario file and as a Python dict below.
A regex read of the scenario files keeps the two in step. The expected shortest
plan length comes from a breadth-first search (tests/blocks_oracle.py), which
shares no code with alc. The planner is run through its command line,
``python -m alc plan DOMAIN SCENARIO --format json``, whose output must hold
``length`` (an int) and ``plan`` (a list of ``{"step": int, "actions": [str]}``);
the returned plan is replayed in the simulator below, which checks that every
action is legal and that the goal holds at the end.
"""

from __future__ import annotations

import json
import re
import subprocess
import sys
from functools import lru_cache
from itertools import product
from pathlib import Path

import pytest

from blocks_oracle import TABLE, State, moves, shortest_plan_length, state_of

ROOT = Path(__file__).resolve().parent.parent
BLOCKS = ROOT / "domains" / "blocks"
DOMAIN = BLOCKS / "blocks.al"


def towers(*stacks: str) -> dict[str, str]:
    """``towers("b3 b1 b6", "b2 b5")``: the on-map of towers listed bottom first."""
    on = {}
    for stack in stacks:
        below = TABLE
        for block in stack.split():
            on[block] = below
            below = block
    return on


def chain(stack: str) -> set[tuple[str, str]]:
    """The goal pairs of one tower listed bottom first (its bottom on the table)."""
    return set(towers(stack).items())


# name -> blocks, initial on-map (complete), goal on-pairs (partial allowed),
# and the shortest plan length known independently of any search.
INSTANCES = {
    "tower3": dict(
        blocks=["b1", "b2", "b3"],
        initial=towers("b3 b2 b1"),
        goal=chain("b1 b2 b3"),
        known=3,
    ),
    "sussman": dict(
        blocks=["a", "b", "c"],
        initial=towers("a c", "b"),
        goal={("a", "b"), ("b", "c")},
        known=3,
    ),
    "tower5_reverse": dict(
        blocks=["b1", "b2", "b3", "b4", "b5"],
        initial=towers("b5 b4 b3 b2 b1"),
        goal=chain("b1 b2 b3 b4 b5"),
        known=5,
    ),
    "tower7_build": dict(
        blocks=["b1", "b2", "b3", "b4", "b5", "b6", "b7"],
        initial=towers("b3 b1 b6", "b2 b5", "b7 b4"),
        goal=chain("b1 b2 b3 b4 b5 b6 b7"),
        # 9: all seven blocks are out of place, and b6 (on b1) and b5 (on b2) must
        # each move twice, since b1 and b2 must move before b5 and b6 can reach
        # their goal places; TOWER7_HAND_PLAN attains it.
        known=9,
    ),
    "solved4": dict(
        blocks=["b1", "b2", "b3", "b4"],
        initial=towers("b2 b1", "b4 b3"),
        goal={("b1", "b2"), ("b3", "b4"), ("b4", TABLE)},
        known=0,
    ),
}

# A hand-written shortest plan for the largest instance, checked by the simulator.
TOWER7_HAND_PLAN = [
    ("b6", TABLE), ("b5", TABLE), ("b1", TABLE), ("b2", "b1"), ("b3", "b2"),
    ("b4", "b3"), ("b5", "b4"), ("b6", "b5"), ("b7", "b6"),
]


# --- an independent simulator and breadth-first search ------------------------

def legal(state: State, blocks: list[str], block: str, dest: str) -> str | None:
    """Why put(block, dest) cannot happen in state, or None if it can."""
    on = dict(state)
    covered = set(on.values()) - {TABLE}
    if block not in blocks:
        return f"{block} is not a block"
    if dest != TABLE and dest not in blocks:
        return f"{dest} is neither a block nor the table"
    if block == dest:
        return "a block cannot go onto itself"
    if block in covered:
        return f"{block} is not clear"
    if dest in covered:
        return f"{dest} is not clear"
    if on[block] == dest:
        return f"{block} is already on {dest}"
    return None


def apply(state: State, block: str, dest: str) -> State:
    on = dict(state)
    on[block] = dest
    return state_of(on)


def successors(state: State):
    """The states one legal put away, by the oracle's moves
    (test_successors_agree_with_legal checks them against legal())."""
    return [after for _, after in moves(state)]


@lru_cache(maxsize=None)
def bfs_length(name: str) -> int | None:
    inst = INSTANCES[name]
    return shortest_plan_length(inst["initial"], inst["goal"])


def is_well_formed(blocks: list[str], on: dict[str, str]) -> bool:
    """Every block on one thing, at most one block on a block, no cycles."""
    if set(on) != set(blocks) or not set(on.values()) <= set(blocks) | {TABLE}:
        return False
    below = [l for l in on.values() if l != TABLE]
    if len(below) != len(set(below)):
        return False
    for block in blocks:
        seen, cur = set(), block
        while cur != TABLE:
            if cur in seen:
                return False
            seen.add(cur)
            cur = on[cur]
    return True


# --- reading the scenario files (only the on-facts and objects) ---------------

_COMMENT = re.compile(r"%\*.*?\*%|%[^\n]*", re.S)
_SECTION = re.compile(
    r"\b(sorts|objects|statics|fluents|actions|laws|initially|history|goal)\b")
_ON = re.compile(r"(?<![-\w])on\(\s*(\w+)\s*,\s*(\w+)\s*\)")
_OBJECTS = re.compile(r"([\w\s,]+):\s*(\w+)\s*\.")


def sections(path: Path) -> dict[str, str]:
    text = _COMMENT.sub(" ", path.read_text(encoding="utf-8"))
    parts = _SECTION.split(text)
    found: dict[str, str] = {}
    for keyword, body in zip(parts[1::2], parts[2::2]):
        found[keyword] = found.get(keyword, "") + body
    return found


def read_scenario(path: Path):
    found = sections(path)
    blocks = [name.strip()
              for names, sort in _OBJECTS.findall(found.get("objects", ""))
              if sort == "block" for name in names.split(",")]
    initial = _ON.findall(found.get("initially", ""))
    goal = _ON.findall(found.get("goal", ""))
    return blocks, initial, goal


# --- tests ---------------------------------------------------------------------

NAMES = sorted(INSTANCES)


def test_every_scenario_file_is_listed():
    files = {p.stem for p in BLOCKS.glob("*.al")} - {"blocks"}
    assert files == set(INSTANCES)


@pytest.mark.parametrize("name", NAMES)
def test_dict_matches_scenario_file(name):
    inst = INSTANCES[name]
    blocks, initial, goal = read_scenario(BLOCKS / f"{name}.al")
    assert sorted(blocks) == sorted(inst["blocks"])
    assert len(initial) == len(set(initial)), "duplicate initial on-facts"
    assert dict(initial) == inst["initial"] and len(initial) == len(inst["initial"])
    assert set(goal) == inst["goal"]
    assert is_well_formed(inst["blocks"], inst["initial"])


@pytest.mark.parametrize("name", NAMES)
def test_bfs_shortest_length(name):
    assert bfs_length(name) == INSTANCES[name]["known"]


@pytest.mark.parametrize("name", NAMES)
def test_successors_agree_with_legal(name):
    inst = INSTANCES[name]
    blocks = inst["blocks"]
    # the initial state and every state one or two moves away
    frontier = {state_of(inst["initial"])}
    for _ in range(2):
        frontier |= {n for s in frontier for n in successors(s)}
    for state in frontier:
        by_legal = {apply(state, b, d) for b, d in product(blocks, [*blocks, TABLE])
                    if legal(state, blocks, b, d) is None}
        assert set(successors(state)) == by_legal


def test_simulator_on_hand_plan():
    inst = INSTANCES["tower7_build"]
    state = state_of(inst["initial"])
    plan = TOWER7_HAND_PLAN
    assert len(plan) == inst["known"]
    for block, dest in plan:
        assert legal(state, inst["blocks"], block, dest) is None, (block, dest)
        state = apply(state, block, dest)
    assert inst["goal"] <= state
    # and the simulator refuses illegal moves
    start = state_of(inst["initial"])
    assert legal(start, inst["blocks"], "b1", TABLE) == "b1 is not clear"
    assert legal(start, inst["blocks"], "b6", "b1") is not None  # already there
    assert legal(start, inst["blocks"], "b6", "b6") is not None
    assert legal(start, inst["blocks"], "b6", "b7") == "b7 is not clear"
    assert legal(start, inst["blocks"], "b6", "b4") is None


_PUT = re.compile(r"^put\((\w+),(\w+)\)$")


def run_planner(name: str) -> dict:
    result = subprocess.run(
        [sys.executable, "-m", "alc", "plan", str(DOMAIN), str(BLOCKS / f"{name}.al"),
         "--format", "json"],
        capture_output=True, text=True, timeout=60, cwd=ROOT,
    )
    assert result.returncode == 0, f"alc plan failed:\n{result.stderr}"
    return json.loads(result.stdout)


@pytest.mark.parametrize("name", NAMES)
def test_planner_finds_shortest_plan(name):
    inst = INSTANCES[name]
    expected = bfs_length(name)
    output = run_planner(name)
    assert output["length"] == expected

    plan = sorted(output["plan"], key=lambda entry: entry["step"])
    steps = [entry["step"] for entry in plan]
    assert steps == list(range(expected)), "one entry per step, numbered from 0"

    state = state_of(inst["initial"])
    for entry in plan:
        assert len(entry["actions"]) == 1, f"step {entry['step']}: {entry['actions']}"
        action = re.sub(r"\s+", "", entry["actions"][0])
        match = _PUT.match(action)
        assert match, f"step {entry['step']}: unexpected action {action!r}"
        block, dest = match.groups()
        why = legal(state, inst["blocks"], block, dest)
        assert why is None, f"step {entry['step']}: {action} is illegal: {why}"
        state = apply(state, block, dest)
    assert inst["goal"] <= state, f"plan ends in {sorted(state)}, goal {sorted(inst['goal'])}"
