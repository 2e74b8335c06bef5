"""Writes the suite's scenario files: ``python -m bench.suite.generate``.

Each instance is a function of a few parameters (and, for miconic, a seed), so
the files are the same on every run; they are kept in the repository beside
their domains, and test_bench_suite checks that they match what this writes."""

from __future__ import annotations

import random
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent


def _objects(sort: str, names) -> str:
    return f"  {', '.join(names)} : {sort}.\n"


def _header(text: str) -> str:
    return "".join(f"% {line}\n" if line else "%\n" for line in text.split("\n")) + "\n"


def gripper(balls: int, rooms: int = 2) -> str:
    """The balls spread in turn over every room but the last, the robot in the
    first; the goal: every ball in the last room."""
    names = [f"b{i}" for i in range(1, balls + 1)]
    room = [f"room{chr(ord('a') + i)}" for i in range(rooms)]
    start = {b: room[i % (rooms - 1)] for i, b in enumerate(names)}
    text = _header(f"{balls} balls from {', '.join(room[:-1])} to {room[-1]} (bench/suite/generate.py).")
    text += "objects\n" + _objects("room", room) + _objects("gripper", ["left", "right"])
    text += _objects("ball", names)
    text += f"\ninitially\n  robby({room[0]}).\n" + "".join(f"  loc({b}, {start[b]}).\n" for b in names)
    text += "\ngoal\n" + "".join(f"  loc({b}, {room[-1]}).\n" for b in names)
    return text


def miconic(floors: int, passengers: int, seed: int) -> str:
    rng = random.Random(seed)
    floor = [f"f{i}" for i in range(floors)]
    people = [f"p{i}" for i in range(1, passengers + 1)]
    trips = []
    for _ in people:
        origin, destin = rng.sample(floor, 2)
        trips.append((origin, destin))
    text = _header(f"{floors} floors, {passengers} passengers, seed {seed} (bench/suite/generate.py).")
    text += "objects\n" + _objects("floor", floor) + _objects("passenger", people)
    text += "\nlaws\n" + "".join(f"  origin({p}, {o}).\n  destin({p}, {d}).\n"
                                 for p, (o, d) in zip(people, trips))
    text += "\ninitially\n  lift(f0).\n" + "".join(f"  -boarded({p}).\n  -served({p}).\n" for p in people)
    text += "\ngoal\n" + "".join(f"  served({p}).\n" for p in people)
    return text


def hanoi(pegs: int, discs: int) -> str:
    disc = [f"d{i}" for i in range(1, discs + 1)]   # d1 the smallest
    peg = [f"p{i}" for i in range(1, pegs + 1)]
    text = _header(f"{discs} discs from peg p1 to peg p{pegs}, {pegs} pegs (bench/suite/generate.py).")
    text += "objects\n" + _objects("disc", disc) + _objects("peg", peg)
    text += "\nlaws\n" + "".join(f"  fits({a}, {b}).\n" for i, a in enumerate(disc) for b in disc[i + 1:])

    def stack(where: str) -> list[str]:
        return [f"on({a}, {b})" for a, b in zip(disc, disc[1:])] + [f"on({disc[-1]}, {where})"]

    text += "\ninitially\n" + "".join(f"  {f}.\n" for f in stack(peg[0]))
    text += "\ngoal\n" + "".join(f"  {f}.\n" for f in stack(peg[-1]))
    return text


def _grid(picture: str) -> dict[tuple[int, int], str]:
    return {(r, c): ch for r, line in enumerate(picture.strip("\n").split("\n"))
            for c, ch in enumerate(line) if ch != "#"}


def _cell(rc: tuple[int, int]) -> str:
    return f"c{rc[0]}_{rc[1]}"


_DIRECTIONS = ((0, 1), (1, 0), (0, -1), (-1, 0))


def sokoban(picture: str) -> str:
    """A level in the usual notation: # wall, space floor, $ box, . goal,
    * box on a goal, @ player, + player on a goal."""
    grid = _grid(picture)
    cells = sorted(grid)
    adj, inline = [], []
    for r, c in cells:
        for dr, dc in _DIRECTIONS:
            if (r + dr, c + dc) in grid:
                adj.append(((r, c), (r + dr, c + dc)))
                if (r + 2 * dr, c + 2 * dc) in grid:
                    inline.append(((r, c), (r + dr, c + dc), (r + 2 * dr, c + 2 * dc)))
    text = _header("A Sokoban level (bench/suite/generate.py):\n" + picture.strip("\n"))
    text += "objects\n" + _objects("cell", [_cell(x) for x in cells])
    text += "\nlaws\n" + "".join(f"  adj({_cell(a)}, {_cell(b)}).\n" for a, b in adj)
    text += "".join(f"  inline({_cell(a)}, {_cell(b)}, {_cell(c)}).\n" for a, b, c in inline)
    player = next(x for x in cells if grid[x] in "@+")
    text += f"\ninitially\n  player({_cell(player)}).\n"
    text += "".join(f"  {'' if grid[x] in '$*' else '-'}box({_cell(x)}).\n" for x in cells)
    text += "\ngoal\n" + "".join(f"  box({_cell(x)}).\n" for x in cells if grid[x] in ".*+")
    return text


def visit(picture: str) -> str:
    """A grid: # wall, . a cell, x a target cell, @ the start (visited)."""
    grid = _grid(picture)
    cells = sorted(grid)
    start = next(x for x in cells if grid[x] == "@")
    text = _header("Visit every target x, from @ (bench/suite/generate.py):\n" + picture.strip("\n"))
    text += "objects\n" + _objects("cell", [_cell(x) for x in cells])
    text += "\nlaws\n" + "".join(f"  adj({_cell((r, c))}, {_cell((r + dr, c + dc))}).\n"
                                 for r, c in cells for dr, dc in _DIRECTIONS if (r + dr, c + dc) in grid)
    text += f"\ninitially\n  at({_cell(start)}).\n"
    text += "".join(f"  {'' if x == start else '-'}visited({_cell(x)}).\n" for x in cells)
    text += "\ngoal\n" + "".join(f"  visited({_cell(x)}).\n" for x in cells if grid[x] == "x")
    return text


def jugs(capacities: tuple[int, ...], wanted: dict[int, int]) -> str:
    """Empty jugs j1.. of the capacities; ``wanted``: jug number -> amount."""
    names = [f"j{i}" for i in range(1, len(capacities) + 1)]
    text = _header(f"Jugs of {', '.join(map(str, capacities))} litres, empty; wanted: "
                   + ", ".join(f"{a} in j{j}" for j, a in sorted(wanted.items())) + " (bench/suite/generate.py).")
    text += "objects\n" + _objects("jug", names)
    text += "\nlaws\n" + "".join(f"  cap({j}, {c}).\n" for j, c in zip(names, capacities))
    text += "\ninitially\n" + "".join(f"  water({j}, 0).\n" for j in names)
    text += "\ngoal\n" + "".join(f"  water(j{j}, {a}).\n" for j, a in sorted(wanted.items()))
    return text


SOKOBAN_A = """
#########
#.  #   #
#  $  $ #
##  #  ##
#. $@ $ #
#  .   .#
#########
"""

SOKOBAN_B = """
#########
#   #   #
# $   $ #
#  #.#  #
# .$@$. #
#   .   #
#########
"""

VISIT_A = """
############
#x...#....x#
#.#.....#..#
#...x#x....#
#.#..@..#.x#
#x...#...#.#
#..x...#x.x#
#x...#....x#
############
"""

VISIT_B = """
#############
#x...#....x.#
#.#.....#...#
#...x#x....x#
#.#..@..#.x.#
#x...#...#..#
#..x...#...x#
#x...#....x.#
#############
"""

# name -> (domain, scenario text); the domain's folder holds its AL file and hand.lp.
INSTANCES = {
    "gripper_6": ("gripper", lambda: gripper(6)),
    "gripper_5_3": ("gripper", lambda: gripper(5, rooms=3)),
    "miconic_6_7": ("miconic", lambda: miconic(6, 7, 5)),
    "miconic_8_7": ("miconic", lambda: miconic(8, 7, 2)),
    "hanoi_3_6": ("hanoi", lambda: hanoi(3, 6)),
    "hanoi_4_7": ("hanoi", lambda: hanoi(4, 7)),
    "sokoban_a": ("sokoban", lambda: sokoban(SOKOBAN_A)),
    "sokoban_b": ("sokoban", lambda: sokoban(SOKOBAN_B)),
    "visit_a": ("visit", lambda: visit(VISIT_A)),
    "visit_b": ("visit", lambda: visit(VISIT_B)),
    "jugs_13_19_3": ("jugs", lambda: jugs((13, 19), {2: 3})),
    "jugs_13_19_9": ("jugs", lambda: jugs((13, 19), {2: 9})),
}


def path(name: str) -> Path:
    return HERE / INSTANCES[name][0] / f"{name}.al"


def main() -> int:
    for name, (domain, make) in INSTANCES.items():
        path(name).write_text(make(), encoding="utf-8")
        print(f"wrote {path(name).relative_to(HERE.parent.parent)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
