"""Drawing a trial: what the agent knows (a scenario) and what is true (a world).

Trial i of an experiment with seed s takes ``SeedSequence(s).spawn(n)[i]``
(made directly as ``SeedSequence(s, spawn_key=(i,))``, the same sequence for any
n), and from it two: ``(i, 0)`` draws the trial (task, places, doors, the
exogenous schedule) and ``(i, 1)`` seeds the world. Every system runs on a fresh
world from the same sequence: the same true initial state, the same exogenous
schedule, the same motion and sensing streams (paired trials).

The agent knows the true initial state, except in a fetch task, where the
dish's place is left to the domain's defaults and the world puts it at the
default place (a2) with probability ``fetch.p_default``, else in a kitchen area.
Exogenous events are drawn in advance, per world step (one per executed
attempt): each door is locked with probability ``exogenous.lock`` and each
person walks to an area drawn uniformly with probability ``exogenous.move_person``;
the world lets an event happen only where it can.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass
from types import MappingProxyType

import numpy as np

from alc.experiment.maps import Map
from alc.experiment.tasks import KINDS, TaskConfig
from alc.runtime.worldfile import Exogenous, Motion, Sensing, WorldConfig

ROBOT, HELD, FETCHED = "rob1", "ds1", "ds2"


def sequence(seed: int, trial: int) -> np.random.SeedSequence:
    """Trial ``trial``'s child of ``SeedSequence(seed)``: the one spawn gives."""
    return np.random.SeedSequence(seed, spawn_key=(trial,))


def world_sequence(seed: int, trial: int) -> np.random.SeedSequence:
    return np.random.SeedSequence(seed, spawn_key=(trial, 1))


@dataclass(frozen=True)
class Trial:
    """One drawn trial: the task, the agent's scenario (AL text), the world's
    truth beyond it and its noise, and the agent's calibration (None: the domain's)."""

    index: int
    kind: str
    scenario: str
    initial: dict[str, bool]
    events: tuple[tuple[str, int], ...]
    p_fail: float | None
    sensing: tuple[float | None, float | None]
    calibration: dict | None
    summary: str

    def world_config(self) -> WorldConfig:
        motion = {"default": Motion(self.p_fail)} if self.p_fail is not None else {}
        pt, pf = self.sensing
        sensing = {"default": Sensing(pt, pf, None)} if pt is not None or pf is not None else {}
        return WorldConfig(initial=MappingProxyType(dict(self.initial)), motion=MappingProxyType(motion),
                           sensing=MappingProxyType(sensing),
                           exogenous=tuple(Exogenous(action, at=(step,)) for action, step in self.events))

    def key(self) -> str:
        """What identifies the compiled artifact this trial needs."""
        text = self.scenario + json.dumps(self.calibration, sort_keys=True)
        return hashlib.sha256(text.encode()).hexdigest()[:16]


def draw(config: TaskConfig, world_map: Map, seed: int, index: int) -> Trial:
    """Trial ``index`` of ``config`` on ``world_map``: a pure function of its arguments."""
    rng = np.random.Generator(np.random.PCG64(np.random.SeedSequence(seed, spawn_key=(index, 0))))
    v = config.values
    areas = world_map.of("area")
    weights = np.array([v["tasks"][k] for k in KINDS], dtype=float)
    kind = KINDS[int(rng.choice(len(KINDS), p=weights / weights.sum()))]

    def pick(choices):
        return str(choices[int(rng.integers(len(choices)))])

    start = pick(v["start"]["robot"] or areas)
    placed = v["objects"]["areas"] or areas
    where = {}
    for sort in ("table", "chair", "person", "dish"):
        for thing in world_map.of(sort):
            where[thing] = pick(placed)
    doors = {door: bool(rng.random() < v["doors"]["p_open"]) for door in world_map.of("door")}
    persons = world_map.of("person")
    lines, objects, initial = [], [], {}
    holding = None
    if kind == "deliver":
        holding = HELD
        target = pick([a for a in (v["deliver"]["to"] or areas) if a != start] or [a for a in areas if a != start])
        goal = f"has_location({HELD}, {target}), -in_hand({ROBOT}, {HELD})"
        summary = f"deliver {HELD} from {start} to {target}"
    elif kind == "seat":
        person, table = persons[0], world_map.of("table")[0]
        where[table] = pick([a for a in placed if a != where[person]] or [a for a in areas if a != where[person]])
        goal = f"has_location({person}, L), has_location({table}, L), place(L)"
        summary = f"seat {person} (at {where[person]}) at {table} (at {where[table]}); robot at {start}"
    else:
        objects.append(f"  {FETCHED} : dish.")
        kitchen = [a for a in areas if world_map.room_of.get(a) == "kitchen"] or list(areas)
        truth = "a2" if rng.random() < v["fetch"]["p_default"] else pick(kitchen)
        initial[f"has_location({FETCHED},{truth})"] = True
        target = pick([a for a in areas if a not in (truth, "a2")])   # a2: where the default puts it
        goal = f"has_location({FETCHED}, {target}), -in_hand({ROBOT}, {FETCHED})"
        summary = f"fetch {FETCHED} (truly at {truth}) to {target}; robot at {start}"
    lines.append(f"  has_location({ROBOT}, {start}).")
    lines.append(f"  in_hand({ROBOT}, {holding})." if holding else f"  -in_hand({ROBOT}, {HELD}).")
    for thing, area in where.items():
        if thing != holding:
            lines.append(f"  has_location({thing}, {area}).")
    for door, is_open in doors.items():
        lines += [f"  {'' if is_open else '-'}is_open({door}).", f"  -locked({door})."]
    lines += [f"  -located({ROBOT}, {p})." for p in persons]
    scenario = (("objects\n" + "\n".join(objects) + "\n\n") if objects else "") + \
        "initially\n" + "\n".join(lines) + f"\n\ngoal\n  {goal}.\n"
    events = []
    horizon = v["limits"]["max_steps"] * v["agent"]["attempts"]
    for step in range(horizon):       # a fixed number of draws per step, whatever the rates
        for door in world_map.of("door"):
            if rng.random() < v["exogenous"]["lock"]:
                events.append((f"lock({door})", step))
        for person in persons:
            moves, to = rng.random() < v["exogenous"]["move_person"], pick(areas)
            if moves:
                events.append((f"move_person({person},{to})", step))
    p_fail = v["motion"]["p_fail"]
    pt, pf = v["sensing"]["p_seen_if_true"], v["sensing"]["p_seen_if_false"]
    calibration = None
    if v["agent"]["calibrated"] and (p_fail is not None or pt is not None or pf is not None):
        defaults = {}
        if p_fail is not None:
            # a calibration's probabilities lie strictly between 0 and 1 (R102)
            defaults["p_success"] = min(0.999, max(0.001, round(1.0 - p_fail, 12)))
        if pt is not None:
            defaults["p_observed_if_true"] = pt
        if pf is not None:
            defaults["p_observed_if_false"] = pf
        calibration = {"defaults": defaults}
    return Trial(index, kind, scenario, initial, tuple(events), p_fail, (pt, pf), calibration, summary)
