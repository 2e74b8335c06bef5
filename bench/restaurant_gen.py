"""A scaled-up restaurant: the shipped domain's laws over a generated building.

Areas a1..aN lie in a line, five to a room, with a door between neighbouring
rooms; tables, dishes and people in proportion. ``domain(n)`` is the AL text;
``walk(n, steps)`` a history in which the robot walks down the line from a4, opening each
door it meets, and finds at the end that the first door it opened is closed.
"""

from __future__ import annotations

import re
from pathlib import Path

SHIPPED = Path(__file__).resolve().parent.parent / "domains" / "restaurant" / "restaurant.al"
ROOM = 5


def _places(areas: int) -> list[str]:
    """The line of places: areas, with a door after every ROOM areas."""
    line = []
    for index in range(1, areas + 1):
        line.append(f"a{index}")
        if index % ROOM == 0 and index < areas:
            line.append(f"d{index // ROOM}")
    return line


def _rooms(areas: int) -> list[str]:
    """The first room is the dining room and the last the kitchen, as in the paper."""
    count = (areas + ROOM - 1) // ROOM
    return ["dining"] + [f"room{i}" for i in range(2, count)] + (["kitchen"] if count > 1 else [])


def domain(areas: int) -> str:
    text = SHIPPED.read_text(encoding="utf-8")
    names = _rooms(areas)
    rooms = len(names)
    doors = rooms - 1
    things = max(1, areas // ROOM)
    objects = [
        "objects",
        "  rob1 : robot.",
        f"  {', '.join(f'p{i}' for i in range(1, max(1, areas // 10) + 1))} : person.",
        f"  {', '.join(names)} : room.",
        "  f1 : floor.",
        f"  {', '.join(f'a{i}' for i in range(1, areas + 1))} : area.",
        f"  {', '.join(f'd{i}' for i in range(1, doors + 1))} : door." if doors else "",
        f"  {', '.join(f't{i}' for i in range(1, things + 1))} : table.",
        "  c1 : chair.",
        f"  {', '.join(f'ds{i}' for i in range(1, things + 1))} : dish.",
        "  table, chair, dish, furniture : class.",
        "  white, brown : color.",
        "  small, medium, large : size.",
        "",
    ]
    text = re.sub(r"^objects\n(?:  .*\n)+", "\n".join(o for o in objects if o is not None) + "\n",
                  text, count=1, flags=re.M)
    line = _places(areas)
    facts = [f"  connected({a}, {b})." for a, b in zip(line, line[1:])]
    facts.append("  connected(X, Y) if connected(Y, X).")
    facts += [f"  belongs(a{i}, {names[(i - 1) // ROOM]})." for i in range(1, areas + 1)]
    facts += [f"  belongs({room}, f1)." for room in names]
    facts.append("  belongs(X, Z) if belongs(X, Y), belongs(Y, Z).")
    text = re.sub(r"  % --- the map\n(?:.*\n)*?\n", "  % --- the map\n" + "\n".join(facts) + "\n\n",
                  text, count=1)
    # The shipped defaults name area a2 and the kitchen, which are not here.
    return text[:text.index("\ndefaults")] + "\n"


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
