"""Shortest plan lengths by breadth-first search over each instance's explicit
state space, in plain Python: the independent check of both encodings.

Each domain's model below is written from the domain's description (the
comment at the top of its AL file), not from either encoding: a state is a
tuple, ``successors`` yields every applicable action (as text, the way alc
prints it) with the state it leads to, and ``atoms`` gives the fluents true in a
state as tuples, so that a goal (a set of atoms) is reached where all of them
hold. ``replay`` checks a plan found by an encoding against the same model."""

from __future__ import annotations

from collections import deque
from collections.abc import Iterator

from bench.suite.scenario import Atom, Scenario


class Gripper:
    def __init__(self, s: Scenario):
        self.rooms, self.grippers, self.balls = s.objects["room"], s.objects["gripper"], s.objects["ball"]
        where = {a[1]: a[2] for a in s.initially if a[0] == "loc"}
        robby = next(a[1] for a in s.initially if a[0] == "robby")
        self.initial = (robby, tuple(where[b] for b in self.balls))

    def successors(self, state) -> Iterator[tuple[str, tuple]]:
        robby, where = state
        for room in self.rooms:
            if room != robby:
                yield f"move({room})", (room, where)
        for i, ball in enumerate(self.balls):
            if where[i] == robby:
                for g in self.grippers:
                    if g not in where:
                        yield f"pick({ball},{g})", (robby, where[:i] + (g,) + where[i + 1:])
            elif where[i] in self.grippers:
                yield f"drop({ball},{where[i]})", (robby, where[:i] + (robby,) + where[i + 1:])

    def atoms(self, state) -> set[Atom]:
        robby, where = state
        return {("robby", robby)} | {("loc", b, p) for b, p in zip(self.balls, where)}


class Miconic:
    WAITING, BOARDED, SERVED = 0, 1, 2

    def __init__(self, s: Scenario):
        self.floors, self.people = s.objects["floor"], s.objects["passenger"]
        self.origin = {a[1]: a[2] for a in s.statics if a[0] == "origin"}
        self.destin = {a[1]: a[2] for a in s.statics if a[0] == "destin"}
        lift = next(a[1] for a in s.initially if a[0] == "lift")
        status = tuple(self.SERVED if ("served", p) in s.initially else
                       self.BOARDED if ("boarded", p) in s.initially else self.WAITING for p in self.people)
        self.initial = (lift, status)

    def successors(self, state):
        lift, status = state
        for floor in self.floors:
            if floor != lift:
                yield f"go({floor})", (floor, status)
        for i, p in enumerate(self.people):
            if status[i] == self.WAITING and self.origin[p] == lift:
                yield f"board({p})", (lift, status[:i] + (self.BOARDED,) + status[i + 1:])
            elif status[i] == self.BOARDED and self.destin[p] == lift:
                yield f"depart({p})", (lift, status[:i] + (self.SERVED,) + status[i + 1:])

    def atoms(self, state):
        lift, status = state
        return {("lift", lift)} | {("boarded", p) for p, x in zip(self.people, status) if x == self.BOARDED} \
            | {("served", p) for p, x in zip(self.people, status) if x == self.SERVED}


class Hanoi:
    def __init__(self, s: Scenario):
        self.discs, self.pegs = s.objects["disc"], s.objects["peg"]
        self.fits = {(a[1], a[2]) for a in s.statics if a[0] == "fits"} \
            | {(d, p) for d in self.discs for p in self.pegs}
        on = {a[1]: a[2] for a in s.initially if a[0] == "on"}
        self.initial = tuple(on[d] for d in self.discs)

    def successors(self, state):
        covered = set(state)
        for i, disc in enumerate(self.discs):
            if disc in covered:
                continue
            for place in self.discs + self.pegs:
                if place not in covered and place != state[i] and (disc, place) in self.fits:
                    yield f"move({disc},{place})", state[:i] + (place,) + state[i + 1:]

    def atoms(self, state):
        return {("on", d, p) for d, p in zip(self.discs, state)}


class Sokoban:
    def __init__(self, s: Scenario):
        self.adj: dict[str, list[str]] = {}
        for a in s.statics:
            if a[0] == "adj":
                self.adj.setdefault(a[1], []).append(a[2])
        self.inline: dict[str, list[tuple[str, str]]] = {}
        for a in s.statics:
            if a[0] == "inline":
                self.inline.setdefault(a[1], []).append((a[2], a[3]))
        player = next(a[1] for a in s.initially if a[0] == "player")
        self.initial = (player, frozenset(a[1] for a in s.initially if a[0] == "box"))

    def successors(self, state):
        player, boxes = state
        for cell in sorted(self.adj.get(player, ())):
            if cell not in boxes:
                yield f"walk({cell})", (cell, boxes)
        for cell, beyond in sorted(self.inline.get(player, ())):
            if cell in boxes and beyond not in boxes:
                yield f"push({cell},{beyond})", (cell, (boxes - {cell}) | {beyond})

    def atoms(self, state):
        player, boxes = state
        return {("player", player)} | {("box", b) for b in boxes}


class Visit:
    def __init__(self, s: Scenario):
        self.adj: dict[str, list[str]] = {}
        for a in s.statics:
            if a[0] == "adj":
                self.adj.setdefault(a[1], []).append(a[2])
        self.targets = frozenset(a[1] for a in s.goal if a[0] == "visited")
        at = next(a[1] for a in s.initially if a[0] == "at")
        # Only the targets' visits can matter to a goal of visits to targets.
        self.initial = (at, frozenset(a[1] for a in s.initially if a[0] == "visited") & self.targets)

    def successors(self, state):
        at, visited = state
        for cell in sorted(self.adj.get(at, ())):
            yield f"move({cell})", (cell, visited | ({cell} & self.targets))

    def atoms(self, state):
        at, visited = state
        return {("at", at)} | {("visited", c) for c in visited}


class Jugs:
    def __init__(self, s: Scenario):
        self.jugs = s.objects["jug"]
        caps = {a[1]: a[2] for a in s.statics if a[0] == "cap"}
        self.caps = tuple(caps[j] for j in self.jugs)
        water = {a[1]: a[2] for a in s.initially if a[0] == "water"}
        self.initial = tuple(water[j] for j in self.jugs)

    def successors(self, state):
        for i, jug in enumerate(self.jugs):
            if state[i] < self.caps[i]:
                yield f"fill({jug})", state[:i] + (self.caps[i],) + state[i + 1:]
        for i, jug in enumerate(self.jugs):
            if state[i] > 0:
                yield f"empty({jug})", state[:i] + (0,) + state[i + 1:]
        for i, source in enumerate(self.jugs):
            for k, target in enumerate(self.jugs):
                if i != k and state[i] > 0 and state[k] < self.caps[k]:
                    poured = min(state[i], self.caps[k] - state[k])
                    new = list(state)
                    new[i] -= poured
                    new[k] += poured
                    yield f"pour({source},{target})", tuple(new)

    def atoms(self, state):
        return {("water", j, a) for j, a in zip(self.jugs, state)}


MODELS = {"gripper": Gripper, "miconic": Miconic, "hanoi": Hanoi, "sokoban": Sokoban, "visit": Visit,
          "jugs": Jugs}


def shortest(domain: str, scenario: Scenario, limit: int = 5_000_000) -> tuple[int | None, int]:
    """(the length of a shortest plan, or None if there is none, the number of
    states seen); ValueError past ``limit`` states."""
    model = MODELS[domain](scenario)
    goal = scenario.goal
    if goal <= model.atoms(model.initial):
        return 0, 1
    seen = {model.initial}
    frontier = deque([(model.initial, 0)])
    while frontier:
        state, depth = frontier.popleft()
        for _, new in model.successors(state):
            if new in seen:
                continue
            if goal <= model.atoms(new):
                return depth + 1, len(seen) + 1
            seen.add(new)
            if len(seen) > limit:
                raise ValueError(f"more than {limit} states")
            frontier.append((new, depth + 1))
    return None, len(seen)


def replay(domain: str, scenario: Scenario, plan: list[str]) -> bool:
    """Whether ``plan`` (actions as alc prints them, one a step) is executable
    from the initial state in the model and reaches the goal."""
    model = MODELS[domain](scenario)
    state = model.initial
    for action in plan:
        moves = dict(model.successors(state))
        if action.replace(" ", "") not in moves:
            return False
        state = moves[action.replace(" ", "")]
    return scenario.goal <= model.atoms(state)
