"""The narrow interface between the agent and the world it acts in.

The agent (``alc.runtime.agent``) decides and believes; the world is the truth:
the simulator of ``alc.runtime.world``, or a real robot. They meet only here:

    world.execute(action)  -> Executed   the agent asks the world to do a ground action
    world.look(atoms)      -> Looked     ... and to look for ground fluent atoms
    world.scene()          -> Looked     what the world shows unasked (partial scene
                                         descriptions: an object's colour from afar)

Each answer says how long it took in the world's time (seconds of simulated time,
or of the robot's clock), so that a run has a world time as well as a wall time.
Nothing else passes between them: the agent never reads the world's state, and
the world never reads the agent's history or beliefs. A robot adapter implements
these three methods and nothing more (docs/runtime.md has an example).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Mapping, Protocol, Sequence, runtime_checkable


@dataclass(frozen=True, slots=True)
class Executed:
    """The world's answer to ``execute``: how long the attempt took. Whether it had
    its effect is for the agent to find out by looking."""

    action: str
    seconds: float


@dataclass(frozen=True, slots=True)
class Looked:
    """What one look reported: for each ground fluent atom looked for, whether it
    was seen (True) or looked for and not seen (False); and how long it took."""

    seen: Mapping[str, bool] = field(default_factory=lambda: MappingProxyType({}))
    seconds: float = 0.0


@runtime_checkable
class World(Protocol):
    """What an agent needs of a world. Atoms are written as clingo prints them,
    without spaces: ``has_location(rob1,a2)``."""

    def execute(self, action: str) -> Executed:
        """Attempt a ground agent action, e.g. ``move(rob1,a2)``."""
        ...

    def look(self, atoms: Sequence[str]) -> Looked:
        """Look for each of ``atoms`` once."""
        ...

    def scene(self) -> Looked:
        """The observations the world offers without being asked (none, for a
        world with no scene description): attributes of objects in view."""
        ...
