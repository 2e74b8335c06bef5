"""Running an agent in a world: the loop, its events, its journal.

``run(agent, world)`` repeats: decide (check the plan, diagnose, plan again),
act (execute, look, believe, commit), perceive (what the world shows unasked),
until the goal is believed to hold, no plan exists, no explanation restores the
history, a solver call reaches its time limit, or ``max_steps`` actions were
executed. Every step is an ``Event``; ``on_event`` sees each as it happens.

With a journal, each event is appended as one JSON line and flushed before the
loop goes on, and the file is fsynced at each checkpoint (after every action's
commit): a crash, a kill or a power cut loses no committed observation. A
checkpoint holds the agent's whole state (history, assumed explanation, plan,
scene belief, counts). ``resume`` reads a journal, drops what follows its last
checkpoint, gives the agent that state, and lets a world that can (the
simulator) replay the calls it answered up to there, so that a resumed run goes
on exactly as the uninterrupted one would have.
"""

from __future__ import annotations

import json
import os
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, IO

from alc.errors import AlcError
from alc.runtime.agent import (NO_PLAN, REACHED, STEP_LIMIT, TIME_LIMIT, UNEXPLAINED, Agent, Metrics,
                               TimeLimitReached)
from alc.runtime.goal import goal_holds
from alc.runtime.history import Record
from alc.runtime.interface import Executed, Looked, World

JOURNAL_FORMAT = "alc-journal"
JOURNAL_VERSION = 1
OUTCOMES = (REACHED, NO_PLAN, STEP_LIMIT, UNEXPLAINED, TIME_LIMIT)


class JournalError(AlcError):
    """A journal that cannot be resumed or written: the message says why; ``line``
    is the journal's line it is about, where there is one."""

    def __init__(self, message: str, line: int | None = None):
        super().__init__(message)
        self.line = line


@dataclass(frozen=True)
class Event:
    """One thing that happened in a run: its kind, the history's step, the wall
    seconds since the run began, and what the kind carries (docs/runtime.md)."""

    kind: str
    step: int
    wall: float
    data: dict

    def to_json(self) -> dict:
        return {"event": self.kind, "step": self.step, "wall": round(self.wall, 6), **self.data}


@dataclass
class Trace:
    """A run's outcome (what the agent concluded), whether the goal really holds
    in the world (None where the world cannot say), its counts and its events."""

    outcome: str
    message: str
    goal_in_world: bool | None
    steps: int
    metrics: Metrics
    events: list[Event] = field(default_factory=list)
    history: list[Record] = field(default_factory=list)

    def to_json(self) -> dict:
        return {"outcome": self.outcome, "message": self.message, "goal_in_world": self.goal_in_world,
                "steps": self.steps, "metrics": self.metrics.to_json(),
                "history": [r.to_json() for r in self.history]}


class _Recorder:
    """Makes events, hands them to ``on_event`` and the journal, and keeps them."""

    def __init__(self, agent: Agent, on_event, journal: IO[str] | None, started: float):
        self.agent, self.on_event, self.journal, self.started = agent, on_event, journal, started
        self.events: list[Event] = []

    def __call__(self, kind: str, data: dict) -> None:
        event = Event(kind, self.agent.history.now, time.perf_counter() - self.started, data)
        self.events.append(event)
        if self.journal is not None:
            self.journal.write(json.dumps(event.to_json(), sort_keys=True) + "\n")
            self.journal.flush()
            if kind in ("checkpoint", "stop"):
                os.fsync(self.journal.fileno())
        if self.on_event is not None:
            self.on_event(event)


class _Journaled:
    """A world whose every answer is also an event (execute, look, scene): a
    journal then holds the calls a simulated world replays on resume."""

    def __init__(self, world: World, emit):
        self.world, self.emit = world, emit

    def execute(self, action: str) -> Executed:
        executed = self.world.execute(action)
        self.emit("execute", {"action": action, "seconds": executed.seconds})
        return executed

    def look(self, atoms) -> Looked:
        looked = self.world.look(atoms)
        self.emit("look", {"atoms": list(atoms), "seen": _seen(looked), "seconds": looked.seconds})
        return looked

    def scene(self) -> Looked:
        looked = self.world.scene()
        self.emit("scene", {"seen": _seen(looked), "seconds": looked.seconds})
        return looked


def _seen(looked: Looked) -> dict[str, bool]:
    return {atom: bool(seen) for atom, seen in sorted(looked.seen.items())}


def run(agent: Agent, world: World, max_steps: int = 60, on_event: Callable[[Event], None] | None = None,
        journal: str | Path | None = None, resume: str | Path | None = None,
        header: dict | None = None) -> Trace:
    """Run ``agent`` in ``world`` (see the module docstring). ``journal``: the file
    the events are appended to; ``resume``: a journal to continue (and to append
    to, unless ``journal`` names another file). ``header``: what the first event
    records of the run (artifact, world file, seed), checked again on resume."""
    started = time.perf_counter()
    header = dict(header or {}, policy=agent.policy, threshold=agent.threshold, looks=agent.looks,
                  min_looks=agent.min_looks, confidence=agent.confidence, attempts=agent.attempts, max_steps=max_steps)
    state = None
    if resume is not None:
        state, kept = _read_journal(Path(resume), header)
        if journal is not None and Path(journal) != Path(resume) and Path(journal).exists() \
                and Path(journal).stat().st_size:
            raise JournalError(f"the journal to continue into holds a run already")
        journal = journal or resume
    elif journal is not None and Path(journal).is_dir():
        raise JournalError(f"it is a folder, not a journal file")
    elif journal is not None and Path(journal).exists() and Path(journal).stat().st_size:
        raise JournalError(f"the journal holds a run already: resume it with --resume, "
                           "or journal to a new file")
    if state is not None:
        # The agent takes up the checkpoint and the world answers its calls again
        # before the journal loses what follows the checkpoint: a journal refused
        # here is left as it was.
        _restore(agent, world, state)
        _truncate(Path(journal), kept)
    try:
        handle = open(journal, "a", encoding="utf-8") if journal is not None else None
    except OSError as error:
        raise JournalError(f"cannot write the journal: {error.strerror or error}") from None
    try:
        recorder = _Recorder(agent, on_event, handle, started)
        truth = getattr(world, "holds", None)
        journaled = _Journaled(world, recorder)
        if state is None:
            recorder("start", {"format": JOURNAL_FORMAT, "version": JOURNAL_VERSION, **header})
            agent.perceive(journaled, recorder, truth)
        else:
            recorder("resume", {"from_step": agent.history.now})
        outcome, message = _loop(agent, journaled, recorder, max_steps, truth)
        goal = _goal_in_world(agent, world)
        recorder("stop", {"outcome": outcome, "message": message, "goal_in_world": goal,
                          "metrics": agent.metrics.to_json()})
        return Trace(outcome, message, goal, agent.history.now, agent.metrics, recorder.events,
                     list(agent.history.records))
    finally:
        if handle is not None:
            handle.close()


def _loop(agent: Agent, world: _Journaled, emit: _Recorder, max_steps: int, truth) -> tuple[str, str]:
    while True:
        try:
            decision = agent.decide(emit)
            if decision.outcome is not None:
                return decision.outcome, decision.message
            if agent.metrics.actions >= max_steps:
                return STEP_LIMIT, f"{max_steps} actions executed and the goal is not believed to hold"
            agent.act(decision.action, world, emit, truth)
            agent.perceive(world, emit, truth)
        except TimeLimitReached as error:
            return TIME_LIMIT, f"a solver call reached the time limit of {agent.time_limit:g} s ({error})"
        emit("checkpoint", {"state": agent.to_json()})


def _goal_in_world(agent: Agent, world: World) -> bool | None:
    """Whether the scenario's goal holds in the world's true state, where the
    world makes it known (the simulator's ``state`` and ``statics``)."""
    state = getattr(world, "state", None)
    if state is None:
        return None
    return goal_holds(agent.artifact, state, getattr(world, "statics", ()))


def _restore(agent: Agent, world: World, entry: dict) -> None:
    try:
        agent.from_json(entry["state"])
    except (KeyError, TypeError, ValueError, AttributeError) as error:
        raise JournalError(f"the journal's last checkpoint is malformed: {error!r}") from None
    if getattr(world, "replayable", False):
        _replay(world, entry["calls"])


def _replay(world: World, calls: list[dict]) -> None:
    """Ask a deterministic world (the simulator, from the same seed) the calls it
    answered before the checkpoint again, so that it is where it was; an answer
    that differs means the journal is of another world or seed."""
    for call in calls:
        kind = call.get("event")
        try:
            if kind == "execute":
                world.execute(call["action"])
                continue
            looked = world.look(call["atoms"]) if kind == "look" else world.scene()
        except Exception as error:   # a tampered call: a key missing, an action the world does not know
            raise JournalError(f"the journal's {kind} at step {call.get('step')} cannot be asked of the "
                               f"world again: {error}") from None
        if _seen(looked) != call.get("seen"):
            raise JournalError(f"the world answers the journal's {kind} at step {call.get('step')} differently: "
                               "the journal is of another world, seed or artifact")


def _read_journal(path: Path, header: dict) -> tuple[dict | None, list[str]]:
    """The last checkpoint (with the world calls before it) and the lines up to
    it; JournalError if the journal is not one of this run."""
    try:
        lines = path.read_text(encoding="utf-8").splitlines(keepends=True)
    except (OSError, UnicodeDecodeError) as error:
        raise JournalError(f"cannot read the journal: {getattr(error, 'strerror', None) or error}") \
            from None
    last, kept, calls, started = None, 0, [], False
    for number, line in enumerate(lines, 1):
        try:
            event = json.loads(line)
        except json.JSONDecodeError:
            if number == len(lines) and number > 1:
                break   # the last line, cut short by the crash
            raise JournalError(line=number, message="not a journal line (not JSON)") from None
        if not isinstance(event, dict):
            raise JournalError(line=number, message="not a journal event")
        kind = event.get("event")
        if number == 1:
            if kind != "start" or event.get("format") != JOURNAL_FORMAT:
                raise JournalError(line=1, message="not an alc journal (no start event)")
            if event.get("version") != JOURNAL_VERSION:
                raise JournalError(line=1, message=f"journal version {event.get('version')!r}; this alc reads "
                                   f"{JOURNAL_VERSION}")
            differs = sorted(k for k in header if k in event and event[k] != header[k])
            if differs:
                raise JournalError(line=1, message=f"the journal is of another run: its "
                                   + ", ".join(f"{k} {event[k]!r} (now {header[k]!r})" for k in differs))
            kept, started = 1, True
        elif kind == "start":
            raise JournalError(line=number, message="the journal holds a second run")
        elif kind == "stop":
            raise JournalError(line=number, message="the run in this journal has ended; nothing to resume")
        elif kind in ("execute", "look", "scene"):
            calls.append(event)
        elif kind == "checkpoint":
            last, kept = {"state": event.get("state"), "calls": list(calls)}, number
    if not lines or not started:
        raise JournalError(line=1, message="the journal is empty")
    if last is None:
        raise JournalError(line=1, message=f"the journal has no checkpoint yet (the run was cut off before its "
                           "first action was committed): run it again from the start")
    return last, lines[:kept]


def _truncate(path: Path, lines: list[str]) -> None:
    """Make ``path`` hold ``lines``, the journal up to its last checkpoint: what
    follows it is done again."""
    temporary = path.with_name(path.name + ".tmp")
    with open(temporary, "w", encoding="utf-8") as handle:
        handle.writelines(lines)
        handle.flush()
        os.fsync(handle.fileno())
    os.replace(temporary, path)
