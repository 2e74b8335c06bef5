"""Why a scenario fails: the smallest set of laws, history records and goal
literals whose removal restores consistency, or lets a plan exist.

Each droppable statement gets an abnormality atom `alc_off(K)` (a choice, minimised
at priority 3, above the CR rules at 1): the optimal answer sets name what to drop.
"""

from __future__ import annotations

from dataclasses import dataclass

from alc import ast
from alc.emit import domain_text, render_scenario
from alc.lower import history_facts, lower_scenario, relax_domain
from alc.pipeline import Compiled
from alc.solve import CARDINALITY, MINIMAL, Mode, Session

LAW, RECORD, GOAL = "law", "record", "goal"


@dataclass(frozen=True)
class Culprit:
    kind: str                      # law, record or goal
    span: ast.Span


def smallest_relaxation(compiled: Compiled, laws: bool = True, horizon: int | None = None,
                        restoring: bool = True, deadline: float | None = None) -> list[Culprit] | None:
    """What to drop, fewest first. With ``horizon`` the goal must hold there (a
    plan of horizon - current step actions); without, only the history must be
    consistent. None if nothing droppable helps. The count of what is dropped is
    minimised (priority 3), so the CR rules are minimised by count too (priority
    1): whether an explanation exists does not depend on the CR semantics, and
    under the subset semantics clingo would not optimise at all. ``deadline``:
    TimeLimit when it comes first (``alc.solve.Session``)."""
    model = compiled.model
    lowered, law_spans = relax_domain(compiled.lowered_domain) if laws else (compiled.lowered_domain, {})
    domain = domain_text(model, lowered)
    scenario = render_scenario(model, lower_scenario(model, relaxed=True)).text
    now = compiled.lowered_scenario.current_step
    mode = Mode(True, CARDINALITY, MINIMAL, restoring, records=now)
    session = Session([domain, scenario], mode, deadline=deadline)
    target = now if horizon is None else max(horizon, now)
    session.grow(target)
    models = session.models(query=horizon)
    if not models:
        return None
    spans = dict(law_spans)
    for index, (checked, _) in enumerate(history_facts(model)):
        spans[f"record({index})"] = checked.node.span
    goals = {f"goal({i})": c.node for i, c in enumerate(model.goals, start=1)}
    culprits = []
    for atom in models[0]:
        if atom.name != "alc_off":
            continue
        key = atom.arguments[0]
        text = str(key)
        if key.name == "goal":
            node = goals[f"goal({key.arguments[0].number})"]
            span = node.body[key.arguments[1].number].span if len(key.arguments) == 2 else node.span
            culprits.append(Culprit(GOAL, span))
        elif text in spans:
            culprits.append(Culprit(LAW if key.name == "law" else RECORD, spans[text]))
    return sorted(culprits, key=lambda c: (c.span.path, c.span.line, c.span.column))
