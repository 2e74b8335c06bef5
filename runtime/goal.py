"""Whether the scenario's goal holds in a state given as its true atoms: how a
run tells, beside what the agent believes, whether the task is really done in a
simulated world whose truth is known."""

from __future__ import annotations

from typing import Iterable

import clingo

from alc import guard
from alc.names import HOLDS
from alc.runtime.history import History
from alc.runtime.manifest import Manifest


def goal_holds(manifest: Manifest, true_atoms: Iterable[str], statics: Iterable[str] = (),
               history: History | None = None) -> bool:
    """The goal at a state of true fluent atoms (basic and defined; every other
    fluent is false), with the domain's statics and ``statics`` beside. ``history``:
    one the caller keeps, whose scenario text is parsed already."""
    facts = ["#program base."]
    for text in true_atoms:
        atom = clingo.parse_term(text)
        arguments = [*map(str, atom.arguments), "0"]
        facts.append(f"{HOLDS}{atom.name}({','.join(arguments)}).")
    facts += [f"{clingo.parse_term(text)}." for text in statics]
    history = history or History(manifest)
    messages: list[str] = []
    control = clingo.Control(["--models=1"], logger=lambda code, message: messages.append(message),
                             message_limit=20)
    # Only the goal's rules are wanted of step(0): the domain's state constraints
    # at step 0 would only derive what the given state already holds.
    for text in [manifest.program_text(), history.programs()[1], "\n".join(facts) + "\n"]:
        guard.check(text)   # alc.guard.Refused: a program with what alc never writes
        control.add("base", [], text)
    control.ground([("base", []), ("step", [clingo.Number(0)])])
    found: list[bool] = []
    control.solve(on_model=lambda model: found.append(model.contains(clingo.Function("goal", [clingo.Number(0)]))))
    return bool(found and found[0])
