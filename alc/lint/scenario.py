"""W404 and W5xx: the checks on a scenario, with its domain.

W501/W502 run what `alc plan` and `alc explain` run. With a goal: a shortest
plan of at most ``max_steps`` actions from the current step, the history taken as
recorded and, if that has no answer set, explained by a minimal set of exogenous
actions. Without a goal: whether the history is consistent, explained if need
be. When it fails, alc.relax.smallest_relaxation names the fewest laws, history
records and goal literals whose removal lets a plan exist (or the history be
consistent), and each gets a diagnostic at its span.
"""

from __future__ import annotations


from alc import ast
from alc.check import Model
from alc.diagnostics import Diagnostics
from alc.explain import history_session, plan_scenario
from alc.pipeline import Compiled, build
from alc.relax import GOAL, LAW, RECORD, smallest_relaxation

from alc.lint.usage import changeable


def compiled_of(model: Model) -> Compiled:
    """The compiled programs of a checked domain and scenario (from texts in memory)."""
    return build(model, {d.path: d.text for d in model.documents})


def check_goals(model: Model, diagnostics: Diagnostics) -> None:
    """W404: a goal literal on a fluent that no action can change."""
    fluents = {p.name for p in model.signature.fluents()}
    moving = changeable(model)
    for checked in model.goals:
        for condition in checked.node.body:
            if isinstance(condition, ast.Literal) and condition.atom.name in fluents \
                    and condition.atom.name not in moving:
                diagnostics.report("unchangeable-goal", condition.span,
                                   f"no action can change `{condition.atom.name}`: this goal holds from "
                                   "the current step on, or never",
                                   help="check the goal, or add the causal law that changes the fluent")


def check_outcome(model: Model, max_steps: int, diagnostics: Diagnostics,
                  deadline: float | None = None) -> None:
    """W501 (no plan) or W502 (no consistent history), with the culprits;
    alc.solve.TimeLimit if ``deadline`` comes first."""
    compiled = compiled_of(model)
    name = ast.file_name(model.documents[-1].path)
    start = compiled.lowered_scenario.current_step
    if model.goals:
        result = plan_scenario(compiled, max_steps, deadline=deadline)
        if result.status == "found":
            return
        if result.status == "no-plan":
            culprits = smallest_relaxation(compiled, laws=True, horizon=start + max_steps, deadline=deadline)
            _report(diagnostics, "no-plan", culprits, model.goals[0].node.span,
                    f"no plan of at most {max_steps} steps reaches the goal of {name} from step {start}",
                    f"a plan of at most {max_steps} steps exists")
            return
    else:
        if history_session(compiled, interface=False, deadline=deadline) is not None:
            return
    culprits = smallest_relaxation(compiled, laws=True, deadline=deadline)
    first = (model.happenings + model.observations + model.initial)
    anchor = first[-1].node.span if first else model.documents[-1].items[0].span if model.documents[-1].items else None
    _report(diagnostics, "unexplainable-history", culprits, anchor,
            f"no explanation makes the history of {name} up to step {start} consistent",
            "the history is consistent")


def _report(diagnostics: Diagnostics, code: str, culprits, anchor, failure: str, restored: str) -> None:
    if not culprits:
        diagnostics.report(code, anchor, failure + "; no set of laws, records or goal literals to drop was found",
                           help="check the scenario's records against the domain's laws")
        return
    for culprit in culprits:
        what = {LAW: "this law", RECORD: "this record", GOAL: "this goal literal"}[culprit.kind]
        others = [f"{ast.file_name(c.span.path)}:{c.span.line}"
                  for c in culprits if c is not culprit]
        together = f" together with {', '.join(others)}" if others else ""
        diagnostics.report(code, culprit.span,
                           f"{failure}: without {what}{together}, {restored}",
                           help={LAW: "the law may be too strong for this scenario",
                                 RECORD: "the domain's exogenous actions cannot account for this record",
                                 GOAL: "no sequence of actions reaches this literal"}[culprit.kind])

