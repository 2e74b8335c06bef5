"""Maps for experiments: the domain file's own map, or a generated building.

``generate(text, n)`` scales the restaurant's AL text to ``n`` areas a1..aN in a
line, five to a room, with a door between neighbouring rooms; tables, dishes and
people in proportion (moved here from bench/restaurant_gen.py, which imports it).
``read(text)`` reads a map off an AL text: its areas, doors, rooms, what belongs
where, and the objects of each sort, which is what drawing a trial needs.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

ROOM = 5
PAPER = "paper"
_OBJECTS = re.compile(r"^objects\n((?:  .*\n)+)", re.M)
_DECLARED = re.compile(r"^\s*([a-z][\w, ]*?)\s*:\s*(\w+)\s*\.", re.M)
_BELONGS = re.compile(r"^\s*belongs\(\s*(\w+)\s*,\s*(\w+)\s*\)\s*\.", re.M)


def places(areas: int) -> list[str]:
    """The line of places: areas, with a door after every ROOM areas."""
    line = []
    for index in range(1, areas + 1):
        line.append(f"a{index}")
        if index % ROOM == 0 and index < areas:
            line.append(f"d{index // ROOM}")
    return line


def rooms(areas: int) -> list[str]:
    """The first room is the dining room and the last the kitchen, as in the paper."""
    count = (areas + ROOM - 1) // ROOM
    return ["dining"] + [f"room{i}" for i in range(2, count)] + (["kitchen"] if count > 1 else [])


def generate(text: str, areas: int) -> str:
    """The restaurant's AL ``text`` with its objects and map replaced by a line of
    ``areas`` areas; its defaults, which name the paper's a2 and kitchen, dropped."""
    names = rooms(areas)
    doors = len(names) - 1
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
    text = re.sub(r"^objects\n(?:  .*\n)+", "\n".join(o for o in objects if o) + "\n", text, count=1, flags=re.M)
    line = places(areas)
    facts = [f"  connected({a}, {b})." for a, b in zip(line, line[1:])]
    facts.append("  connected(X, Y) if connected(Y, X).")
    facts += [f"  belongs(a{i}, {names[(i - 1) // ROOM]})." for i in range(1, areas + 1)]
    facts += [f"  belongs({room}, f1)." for room in names]
    facts.append("  belongs(X, Z) if belongs(X, Y), belongs(Y, Z).")
    text = re.sub(r"  % --- the map\n(?:.*\n)*?\n", "  % --- the map\n" + "\n".join(facts) + "\n\n",
                  text, count=1)
    return text[:text.index("\ndefaults")] + "\n" if "\ndefaults" in text else text


@dataclass(frozen=True)
class Map:
    """What a trial is drawn over: the objects of each sort and each area's room."""

    name: str
    text: str
    objects: dict[str, tuple[str, ...]]
    room_of: dict[str, str]
    has_defaults: bool

    def of(self, sort: str) -> tuple[str, ...]:
        return self.objects.get(sort, ())


def read(text: str, name: str = PAPER) -> Map:
    """The map of an AL text (the restaurant's, or a generated one)."""
    match = _OBJECTS.search(text)
    objects: dict[str, list[str]] = {}
    for names, sort in _DECLARED.findall(match.group(1) if match else ""):
        objects.setdefault(sort, []).extend(n.strip() for n in names.split(","))
    room_of = {area: room for area, room in _BELONGS.findall(text) if room in objects.get("room", ())}
    return Map(name, text, {sort: tuple(names) for sort, names in objects.items()}, room_of,
               "\ndefaults" in text)


def load(text: str, spec) -> Map:
    """The map ``spec`` names: "paper" (the text's own) or a number of areas."""
    if spec == PAPER:
        return read(text, PAPER)
    return read(generate(text, int(spec)), str(spec))
