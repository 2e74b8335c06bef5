"""A scaled-up restaurant: the shipped domain's laws over a generated building.

Areas a1..aN lie in a line, five to a room, with a door between neighbouring
rooms; tables, dishes and people in proportion (the generator lives in
alc/experiment/maps.py). ``domain(n)`` is the AL text;
``walk(n, steps)`` a history in which the robot walks down the line from a4, opening each
door it meets, and finds at the end that the first door it opened is closed.
"""

from __future__ import annotations

from pathlib import Path

from alc.experiment.maps import ROOM, places as _places, rooms as _rooms  # noqa: F401  (moved there)
from alc.experiment.maps import generate

SHIPPED = Path(__file__).resolve().parent.parent / "domains" / "restaurant" / "restaurant.al"


def domain(areas: int) -> str:
    """The shipped restaurant scaled to ``areas`` areas (alc.experiment.maps.generate)."""
    return generate(SHIPPED.read_text(encoding="utf-8"), areas)


def walk(areas: int, steps: int) -> str:
    """A history of ``steps`` actions and the surprise at its end."""
    line = _places(areas)
    position = ROOM - 2                      # start two places before the first door
    actions, first_door = [], None
    opened_at = None
    while len(actions) < steps - 1 and position + 1 < len(line):
        here = line[position]
        if here.startswith("d") and (not actions or actions[-1] != f"open(rob1, {here})"):
            actions.append(f"open(rob1, {here})")
            if first_door is None:
                first_door, opened_at = here, len(actions)
            continue
        position += 1
        actions.append(f"move(rob1, {line[position]})")
    if first_door is None:
        raise ValueError("the walk meets no door: use more steps")
    lines = ["initially", f"  has_location(rob1, {line[ROOM - 2]}).", "  in_hand(rob1, ds1)."]
    lines += [f"  -is_open({d})." for d in line if d.startswith("d")]
    lines += [f"  -locked({d})." for d in line if d.startswith("d")]
    lines.append("history")
    lines += [f"  hpd({action}, {step})." for step, action in enumerate(actions)]
    lines.append(f"  obs(is_open({first_door}), true, {opened_at}).")
    lines.append(f"  obs(is_open({first_door}), false, {len(actions)}).")
    return "\n".join(lines) + "\n"
