"""Names joined into classes: union-find, for the components of a graph whose
edges are groups of names (lint's parts of a domain, relevance's fluents joined
by state constraints)."""

from __future__ import annotations

from collections.abc import Iterable, Iterator


class Partition:
    def __init__(self, names: Iterable[str] = ()):
        self._parent = {name: name for name in names}

    def root(self, name: str) -> str:
        """The name that stands for ``name``'s class (a name seen first is a class
        of its own)."""
        parent = self._parent
        parent.setdefault(name, name)
        while parent[name] != name:
            parent[name] = parent[parent[name]]   # path halving
            name = parent[name]
        return name

    def join(self, names: Iterable[str]) -> None:
        """Put every one of ``names`` in one class."""
        names = iter(names)
        first = next(names, None)
        if first is None:
            return
        top = self.root(first)
        for name in names:
            self._parent[self.root(name)] = top

    def __iter__(self) -> Iterator[str]:
        return iter(self._parent)

    def classes(self) -> dict[str, set[str]]:
        """Each class's members, by the name that stands for it."""
        members: dict[str, set[str]] = {}
        for name in self._parent:
            members.setdefault(self.root(name), set()).add(name)
        return members
