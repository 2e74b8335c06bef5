"""An independent blocks world for the tests: states, the moves of one clear
block, and breadth-first search for the shortest plans. It shares no code with
alc; tests/test_blocks.py checks its moves against a rule-by-rule legality
check, and tests/test_cli.py its plans on small instances worked by hand."""

from __future__ import annotations

from collections import deque

TABLE = "tab"

State = frozenset  # of (block, what it is on) pairs, one per block


def state_of(on: dict[str, str]) -> State:
    return frozenset(on.items())


def moves(state: State):
    """Each `put(block,target)` that can happen in the state, with the state it
    leads to: a clear block onto the table or onto another clear block, not
    where it already is."""
    on = dict(state)
    covered = set(on.values())
    for block in sorted(on):
        if block in covered:
            continue
        for target in sorted(set(on) | {TABLE}):
            if target == block or target == on[block] or (target != TABLE and target in covered):
                continue
            after = dict(on)
            after[block] = target
            yield f"put({block},{target})", state_of(after)


def _depths(initial: dict[str, str], goal: set) -> tuple[dict[State, int], int | None]:
    """Breadth-first depths from the initial state, as far as the first layer
    that reaches the goal; and that layer's depth (None if no state does)."""
    start = state_of(initial)
    depth = {start: 0}
    queue = deque([start])
    best = None
    while queue:
        state = queue.popleft()
        if best is not None and depth[state] >= best:
            continue
        if goal <= state:
            best = depth[state]
            continue
        for _, after in moves(state):
            if after not in depth:
                depth[after] = depth[state] + 1
                queue.append(after)
    return depth, best


def shortest_plan_length(initial: dict[str, str], goal) -> int | None:
    return _depths(initial, set(goal))[1]


def shortest_plans(initial: dict[str, str], goal) -> list[tuple[str, ...]]:
    """Every shortest action sequence to the goal: the paths along the layers."""
    goal = set(goal)
    depth, best = _depths(initial, goal)
    assert best is not None
    plans = []

    def extend(state, prefix):
        if len(prefix) == best:
            if goal <= state:
                plans.append(tuple(prefix))
            return
        for action, after in moves(state):
            if depth.get(after) == len(prefix) + 1:
                extend(after, prefix + [action])

    extend(state_of(initial), [])
    return plans
