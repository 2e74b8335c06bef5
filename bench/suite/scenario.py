"""Reading a suite scenario file: its objects, static facts, initial facts and
goal, as data for the hand-written encodings (facts) and for the breadth-first
search (tuples). The suite's scenarios are written by generate.py and hold only
ground facts, so a few regular expressions read them."""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

_COMMENT = re.compile(r"%\*.*?\*%|%[^\n]*", re.S)
_SECTION = re.compile(r"\b(objects|laws|initially|goal)\b")
_ATOM = re.compile(r"(-?)\s*([a-z]\w*)\s*(?:\(([^()]*)\))?\s*[.,]")
_OBJECTS = re.compile(r"([\w\s,]+):\s*(\w+)\s*\.")

Atom = tuple  # (name, argument, ...), each argument a str or an int


@dataclass(frozen=True)
class Scenario:
    objects: dict[str, tuple[str, ...]]     # sort -> its objects, in the file's order
    statics: frozenset[Atom]
    initially: frozenset[Atom]              # the true initial facts (the rest are false)
    goal: frozenset[Atom]                   # the goal's atoms, all to hold


def _value(text: str) -> str | int:
    text = text.strip()
    return int(text) if text.lstrip("-").isdigit() else text


def _atoms(body: str, negated_too: bool = False) -> list[Atom]:
    found = []
    for negated, name, args in _ATOM.findall(body):
        if negated and not negated_too:
            continue
        atom = (name,) + tuple(_value(a) for a in args.split(",")) if args else (name,)
        found.append(atom)
    return found


def read(path: Path) -> Scenario:
    """The scenario in ``path`` (a file generate.py wrote)."""
    parts = _SECTION.split(_COMMENT.sub(" ", path.read_text(encoding="utf-8")))
    sections: dict[str, str] = {}
    for keyword, body in zip(parts[1::2], parts[2::2]):
        sections[keyword] = sections.get(keyword, "") + body
    objects: dict[str, tuple[str, ...]] = {}
    for names, sort in _OBJECTS.findall(sections.get("objects", "")):
        objects[sort] = objects.get(sort, ()) + tuple(n.strip() for n in names.split(","))
    goal_text = sections.get("goal", "")
    if re.search(r"(^|[^\w])-\s*[a-z]", goal_text):
        raise ValueError(f"{path}: the suite's goals are positive atoms only")
    return Scenario(objects, frozenset(_atoms(sections.get("laws", ""))),
                    frozenset(_atoms(sections.get("initially", ""))), frozenset(_atoms(goal_text)))


def _term(atom: Atom) -> str:
    name, args = atom[0], atom[1:]
    return f"{name}({','.join(str(a) for a in args)})" if args else name


def facts(scenario: Scenario) -> str:
    """The instance as facts for a hand-written encoding: sort(object) for every
    object, the static facts, init(F) for the true initial facts (every other
    fluent is false at step 0), goal(F) for the goal's atoms."""
    lines = ["#program base."]
    for sort, names in scenario.objects.items():
        lines += [f"{sort}({name})." for name in names]
    lines += [f"{_term(a)}." for a in sorted(scenario.statics, key=str)]
    lines += [f"init({_term(a)})." for a in sorted(scenario.initially, key=str)]
    lines += [f"goal({_term(a)})." for a in sorted(scenario.goal, key=str)]
    return "\n".join(lines) + "\n"
