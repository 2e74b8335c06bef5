"""The sorted signature of a domain: sorts and their hierarchy, object constants,
and the statics, fluents and actions with their argument sorts.

Built by the checker from declarations; read by lowering, the manifest and lint.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

from alc.ast import Span

# The integers clingo holds (32-bit; gringo wraps any other around silently), and
# the bounds of a range it can count through: an interval that ends at the
# largest integer never ends in gringo.
INTEGERS = range(-2 ** 31, 2 ** 31)
RANGE_BOUNDS = range(-2 ** 31, 2 ** 31 - 1)
# The most values a range sort may have (C137): its members are listed, and each
# fluent or action over it is ground for every one of them at every step.
RANGE_LIMIT = 1_000_000


def countable(bounds: tuple[int, int]) -> bool:
    """Whether a range's members can be listed: within clingo's integers (C136)
    and at most RANGE_LIMIT of them (C137)."""
    low, high = bounds
    return low in RANGE_BOUNDS and high in RANGE_BOUNDS and high - low < RANGE_LIMIT

STATIC, BASIC, DEFINED, AGENT, EXOGENOUS = "static", "basic", "defined", "agent", "exogenous"
FLUENT_KINDS = (BASIC, DEFINED)
ACTION_KINDS = (AGENT, EXOGENOUS)


@dataclass(frozen=True, slots=True)
class Sort:
    name: str
    parents: tuple[str, ...]
    span: Span
    range: tuple[int, int] | None = None


@dataclass(frozen=True, slots=True)
class Constant:
    name: str
    sort: str
    span: Span


@dataclass(frozen=True, slots=True)
class Predicate:
    """A static, fluent or action: its kind and the sorts of its arguments."""

    name: str
    kind: str
    args: tuple[str, ...]
    span: Span

    @property
    def is_fluent(self) -> bool:
        return self.kind in FLUENT_KINDS

    @property
    def is_action(self) -> bool:
        return self.kind in ACTION_KINDS


@dataclass
class Signature:
    sorts: dict[str, Sort] = field(default_factory=dict)
    constants: dict[str, Constant] = field(default_factory=dict)
    predicates: dict[str, Predicate] = field(default_factory=dict)

    def declared(self, name: str, constant: bool = False) -> Span | None:
        """The span of whatever already holds this name. Object constants have a
        namespace of their own (an object `table` may name the class of the sort
        `table`); sorts, statics, fluents and actions share the other."""
        tables = (self.constants,) if constant else (self.sorts, self.predicates)
        for table in tables:
            if name in table:
                return table[name].span
        return None

    @cached_property
    def children(self) -> dict[str, tuple[str, ...]]:
        result: dict[str, list[str]] = {name: [] for name in self.sorts}
        for sort in self.sorts.values():
            for parent in sort.parents:
                if parent in result:
                    result[parent].append(sort.name)
        return {name: tuple(sorted(kids)) for name, kids in result.items()}

    @cached_property
    def _descendants(self) -> dict[str, frozenset[str]]:
        # A search from each sort, with no recursion: a chain of 1,000 subsorts
        # overflowed Python's stack. (A cycle, C130, is reported elsewhere; here
        # each sort of it reaches the others.)
        result: dict[str, frozenset[str]] = {}
        children = self.children
        for name in self.sorts:
            found, waiting = {name}, [name]
            while waiting:
                for child in children.get(waiting.pop(), ()):
                    if child in result:
                        found |= result[child]
                    elif child not in found:
                        found.add(child)
                        waiting.append(child)
            result[name] = frozenset(found)
        return result

    def descendants(self, sort: str) -> frozenset[str]:
        """The sort and every sort below it."""
        return self._descendants.get(sort, frozenset({sort}))

    def is_subsort(self, sort: str, of: str) -> bool:
        return sort in self.descendants(of)

    @cached_property
    def _members(self) -> dict[str, tuple]:
        direct: dict[str, list] = {name: [] for name in self.sorts}
        for constant in self.constants.values():
            direct.setdefault(constant.sort, []).append(constant.name)
        for sort in self.sorts.values():
            if sort.range is not None and countable(sort.range):
                # (a range beyond clingo's integers, or too large, has no members)
                direct[sort.name].extend(range(sort.range[0], sort.range[1] + 1))
        members = {}
        for name in self.sorts:
            found: dict = {}
            for sort in sorted(self.descendants(name)):
                for value in direct.get(sort, ()):
                    found[value] = None
            members[name] = tuple(sorted(found, key=lambda v: (isinstance(v, str), v)))
        return members

    def members(self, sort: str) -> tuple:
        """Every constant (or integer) of the sort, its subsorts' included."""
        return self._members.get(sort, ())

    @cached_property
    def _integer_sorts(self) -> frozenset[str]:
        constant_sorts = {c.sort for c in self.constants.values()}
        return frozenset(
            name for name in self.sorts
            if any(self.sorts[s].range is not None for s in self.descendants(name) if s in self.sorts)
            and not (self.descendants(name) & constant_sorts))

    def is_integer_sort(self, sort: str) -> bool:
        """A sort whose members, if any, are all integers (a range or a union of ranges)."""
        return sort in self._integer_sorts

    def compatible(self, sorts: frozenset[str]) -> bool:
        """Whether some value may belong to every one of these sorts."""
        common = None
        for sort in sorts:
            common = self.descendants(sort) if common is None else common & self.descendants(sort)
        if common:
            return True
        shared = None
        for sort in sorts:
            values = set(self.members(sort))
            shared = values if shared is None else shared & values
        return bool(shared)

    def minimal(self, sorts: frozenset[str]) -> tuple[str, ...]:
        """Drop every sort that has a proper subsort in the set: what remains must
        all hold of a value that belongs to each."""
        return tuple(sorted(s for s in sorts
                            if not any(o != s and self.is_subsort(o, s) for o in sorts)))

    def fluents(self) -> list[Predicate]:
        return [p for p in self.predicates.values() if p.is_fluent]

    def actions(self) -> list[Predicate]:
        return [p for p in self.predicates.values() if p.is_action]

    def agent_actions(self) -> dict[str, int]:
        """The agent actions by name, each with its number of arguments."""
        return {p.name: len(p.args) for p in self.actions() if p.kind == AGENT}

    def statics(self) -> list[Predicate]:
        return [p for p in self.predicates.values() if p.kind == STATIC]
