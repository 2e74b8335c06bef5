"""`alc plan`'s longest plan by default: a long plan is found without --max-steps,
and the search is bounded by time instead."""

import json

from typer.testing import CliRunner

from alc.cli import PLAN_STEPS, app
from helpers import dedent

runner = CliRunner()

LINE = """
sorts
  robot.
  cell = 0..40.
objects
  rob : robot.
fluents
  basic pos(robot, cell).
actions
  agent walk(robot).
  agent stay(robot).
laws
  walk(R) causes pos(R, C + 1) if pos(R, C).
  -pos(R, C2) if pos(R, C1), C1 != C2.
  impossible walk(R) if pos(R, 40).
"""


def files(tmp_path, goal):
    (tmp_path / "line.al").write_text(dedent(LINE), encoding="utf-8")
    (tmp_path / "walk.al").write_text(f"initially\n  pos(rob, 0).\ngoal\n  {goal}.\n", encoding="utf-8")
    return str(tmp_path / "line.al"), str(tmp_path / "walk.al")


def test_a_33_step_plan_needs_no_max_steps(tmp_path):
    result = runner.invoke(app, ["plan", *files(tmp_path, "pos(rob, 33)"), "--format", "json"])
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert data["status"] == "found" and data["length"] == 33 and data["max_steps"] == PLAN_STEPS


def test_max_steps_still_bounds_the_length(tmp_path):
    result = runner.invoke(app, ["plan", *files(tmp_path, "pos(rob, 33)"), "--max-steps", "32"])
    assert result.exit_code == 1 and "no plan of at most 32 steps" in result.stderr


def test_the_search_for_an_unreachable_goal_is_bounded_by_time(tmp_path):
    # The goal asks for two cells at once, which the uniqueness law rules out at
    # every horizon.
    # Searched to the most a history may run to, it takes seconds (17 s on a loaded
    # machine): the time limit comes first.
    result = runner.invoke(app, ["plan", *files(tmp_path, "pos(rob, 0), pos(rob, 1)"),
                                 "--max-steps", "1000", "--time-limit", "0.5"])
    assert result.exit_code == 3, result.output
