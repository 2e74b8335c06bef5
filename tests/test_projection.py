"""Temporal projection: `alc query --at N` after the history's last record, checked
against the textbook's own encoding of the same program (Gelfond and Kahl, ch. 8:
holds/occurs, inertia for both values, the closed world for defined fluents and for
actions), written here and solved with clingo directly."""

import json

import clingo
import pytest
from typer.testing import CliRunner

from alc.cli import app
from helpers import dedent

runner = CliRunner()

# A lamp behind a switch that each flip toggles; whether it is plugged in is not
# known, so whether it is lit is not either.
DOMAIN = """
sorts
  switch.
objects
  s1 : switch.
fluents
  basic on(switch).
  basic plugged.
  defined lit(switch).
  defined dark.
actions
  agent flip(switch).
laws
  flip(S) causes on(S) if -on(S).
  flip(S) causes -on(S) if on(S).
  lit(S) if on(S), plugged.
  dark if -on(s1).
"""

SCENARIO = """
initially
  -on(s1).
history
  hpd(flip(s1), 0).
  hpd(flip(s1), 1).
  hpd(flip(s1), 2).
"""

# The textbook's program for the same domain and history, to horizon n.
TEXTBOOK = """
step(0..n).
basic(on(s1)). basic(plugged).
holds(on(s1), I+1) :- occurs(flip(s1), I), -holds(on(s1), I), step(I+1).
-holds(on(s1), I+1) :- occurs(flip(s1), I), holds(on(s1), I), step(I+1).
holds(lit(s1), I) :- holds(on(s1), I), holds(plugged, I).
holds(dark, I) :- -holds(on(s1), I).
-holds(lit(s1), I) :- step(I), not holds(lit(s1), I).
-holds(dark, I) :- step(I), not holds(dark, I).
holds(F, I+1) :- basic(F), holds(F, I), not -holds(F, I+1), step(I+1).
-holds(F, I+1) :- basic(F), -holds(F, I), not holds(F, I+1), step(I+1).
holds(F, 0) | -holds(F, 0) :- basic(F).
occurs(A, I) :- hpd(A, I).
:- obs(F, true, I), not holds(F, I).
:- obs(F, false, I), not -holds(F, I).
obs(on(s1), false, 0).
hpd(flip(s1), 0). hpd(flip(s1), 1). hpd(flip(s1), 2).
"""


def textbook_answer(fluent: str, step: int) -> str:
    control = clingo.Control(["--models=0", "--warn=none", "-c", f"n={step}"])
    control.add("base", [], TEXTBOOK)
    control.ground([("base", [])])
    values = []
    with control.solve(yield_=True) as handle:
        for model in handle:
            values.append(model.contains(clingo.parse_term(f"holds({fluent}, {step})")))
    assert values, "the textbook program has no answer set"
    return "true" if all(values) else "false" if not any(values) else "unknown"


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    folder = tmp_path_factory.mktemp("projection")
    (folder / "lamp.al").write_text(dedent(DOMAIN), encoding="utf-8")
    (folder / "flips.al").write_text(dedent(SCENARIO), encoding="utf-8")
    return folder / "lamp.al", folder / "flips.al"


def query(files, fluent, step):
    result = runner.invoke(app, ["query", str(files[0]), str(files[1]), fluent, "--at", str(step),
                                 "--format", "json"])
    assert result.exit_code == 0, result.output
    return json.loads(result.stdout)


@pytest.mark.parametrize("fluent", ["on(s1)", "plugged", "lit(s1)", "dark"])
@pytest.mark.parametrize("step", [0, 2, 3, 4, 7])
def test_projection_agrees_with_the_textbook_program(files, fluent, step):
    data = query(files, fluent, step)
    assert data["answer"] == textbook_answer(fluent, step)
    assert data["steps_after_history"] == max(0, step - 3)


def test_after_the_history_nothing_happens_that_it_does_not_record(files):
    # Three flips from off: on at step 3, and on ever after.
    assert query(files, "on(s1)", 3)["answer"] == "true"
    assert query(files, "on(s1)", 10)["answer"] == "true"
    text = runner.invoke(app, ["query", str(files[0]), str(files[1]), "dark", "--at", "5"])
    assert text.exit_code == 0
    assert text.stdout.splitlines() == ["dark at step 5 (2 steps after the history, if nothing more happens): false"]


def test_projection_plans_no_action_where_a_goal_does_not_hold(tmp_path, files):
    # With a goal the history does not reach, the planner's choice of an action must
    # not creep into the steps after the history.
    scenario = tmp_path / "goal.al"
    scenario.write_text(dedent(SCENARIO) + "goal\n  -on(s1).\n", encoding="utf-8")
    data = query((files[0], scenario), "on(s1)", 6)
    assert data["answer"] == "true"
