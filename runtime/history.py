"""The agent's history as it runs: what it did, what it committed, what it assumed.

The compiled scenario is the history's start (its initial observations, records
and goal). As the agent acts it records ``hpd(a, i)`` for each action it executed
and ``obs(f, v, i)`` for each belief it committed; when the history stops being
consistent, the exogenous actions of its explanation are kept apart as assumed
(``hpd`` too, for every later reasoning step, but dropped when a later
observation makes the agent explain the recorded history anew). ``programs``
gives the texts that planning, diagnosis and relevance load: the artifact's
programs with the scenario's current step replaced by the history's.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Iterable

import clingo
import clingo.ast

from alc import guard
from alc.names import NOW
from alc.runtime.manifest import Manifest, ManifestError


@dataclass(frozen=True, slots=True)
class Record:
    """``hpd(atom, step)`` (value None) or ``obs(atom, value, step)``."""

    atom: str
    step: int
    value: bool | None = None

    def fact(self) -> str:
        if self.value is None:
            return f"hpd({self.atom},{self.step})."
        return f"obs({self.atom},{'true' if self.value else 'false'},{self.step})."

    def to_json(self) -> list:
        return [self.atom, self.step] if self.value is None else [self.atom, self.step, self.value]

    @staticmethod
    def from_json(entry) -> Record:
        if not isinstance(entry, list) or len(entry) not in (2, 3) or not isinstance(entry[0], str) \
                or isinstance(entry[1], bool) or not isinstance(entry[1], int) \
                or (len(entry) == 3 and not isinstance(entry[2], bool)):
            raise ValueError(f"not a record: {entry!r}")
        return Record(_atom(entry[0]), entry[1], entry[2] if len(entry) == 3 else None)


def _atom(text: str) -> str:
    """A ground atom as clingo prints it; ValueError if it is not one."""
    try:
        symbol = clingo.parse_term(text)
    except (RuntimeError, ValueError):
        raise ValueError(f"not a ground atom: {text!r}") from None
    if symbol.type != clingo.SymbolType.Function or not symbol.name:
        raise ValueError(f"not a ground atom: {text!r}")
    return str(symbol)


class History:
    """The scenario's history extended by what the agent did and saw."""

    def __init__(self, manifest: Manifest):
        if manifest.scenario_program is None:
            raise ManifestError(f"{manifest.path.name} was compiled without a scenario: compile the domain "
                                "with a scenario that has a goal to run it")
        self.manifest = manifest
        self.start = manifest.current_step
        self.now = manifest.current_step
        self.records: list[Record] = []
        self.assumed: list[Record] = []
        self._scenario = _without_now(manifest.scenario_text())

    def act(self, action: str, facts: Iterable[str]) -> None:
        """Record the action executed at the current step and the ``obs`` facts
        committed about the state after it; the history moves on a step."""
        self.records.append(Record(action, self.now))
        self.now += 1
        for fact in facts:
            self.records.append(_obs(fact))

    def undo(self) -> tuple[str, list[Record]] | None:
        """Take back the last action and what was committed after it (None if the
        history has no action of the agent's since the scenario): the action is
        taken to have failed without effect, which the domain cannot say."""
        last = next((r for r in reversed(self.records) if r.value is None), None)
        if last is None or last.step != self.now - 1:
            return None
        dropped = [r for r in self.records if r.step == self.now and r.value is not None]
        self.records = [r for r in self.records if r is not last and r not in dropped]
        self.now -= 1
        return last.atom, dropped

    def observe(self, facts: Iterable[str]) -> None:
        """Record ``obs`` facts committed about the current state (no action)."""
        for fact in facts:
            self.records.append(_obs(fact))

    def assume(self, exogenous: Iterable[tuple[str, int]]) -> None:
        """The exogenous actions of the explanation the agent now holds (replacing
        the one it held before)."""
        self.assumed = [Record(action, step) for action, step in exogenous]

    def assumed_actions(self) -> list[tuple[str, int]]:
        return [(r.atom, r.step) for r in self.assumed]

    def actions(self, assumed: bool = True) -> list[tuple[str, int]]:
        """Every recorded action (with the assumed exogenous ones) and its step."""
        records = self.records + (self.assumed if assumed else [])
        return [(r.atom, r.step) for r in records if r.value is None]

    def programs(self, assumed: bool = True) -> list[str]:
        """The texts to load: the domain's program, the scenario's without its
        current step, and the records with the history's current step."""
        records = self.records + (self.assumed if assumed else [])
        text = f"#program base.\n{NOW}({self.now}).\n" + "".join(r.fact() + "\n" for r in records)
        return [self.manifest.program_text(), self._scenario, text]


def _obs(fact: str) -> Record:
    """A Record from an ``obs(f,v,i).`` fact as alc.runtime.commit writes it."""
    symbol = clingo.parse_term(fact.rstrip("."))
    atom, value, step = symbol.arguments
    return Record(str(atom), step.number, value.name == "true")


_COMMENT = getattr(clingo.ast.ASTType, "Comment", None)


def _without_now(text: str) -> str:
    """The scenario's program without its `alc_now(N).` fact, as the statements
    clingo parses it into (comments left out)."""
    kept: list[str] = []

    def keep(statement) -> None:
        if statement.ast_type == _COMMENT:
            return
        if statement.ast_type == clingo.ast.ASTType.Rule and not statement.body \
                and statement.head.ast_type == clingo.ast.ASTType.Literal \
                and statement.head.atom.ast_type == clingo.ast.ASTType.SymbolicAtom \
                and str(statement.head.atom).startswith(NOW + "("):
            return
        kept.append(str(statement))

    guard.check(text)   # before clingo's parser, which would read an #include's file
    try:
        clingo.ast.parse_string(text, keep)
    except RuntimeError:
        raise ManifestError("the scenario's program is not a program clingo reads: compile it again") from None
    return "\n".join(kept) + "\n"
