"""Bounds on what one input may cost (docs/security.md): the time limit, Ctrl-C,
inputs that explode, integers that overflow, and nesting too deep to recurse on."""

from __future__ import annotations

import subprocess
import sys
import time
from pathlib import Path

import pytest

from alc import solve
from alc.explain import explain, history_session, plan_scenario, query
from alc.lint import lint_paths
from alc.parse import parse_literal
from alc.diagnostics import Diagnostics
from alc.pipeline import compile_files
from alc.solve import Session, TimeLimit, Unfinished
from bench.gen import blocks_scenario

from tests.helpers import DOMAINS, ROOT

BLOCKS = DOMAINS / "blocks" / "blocks.al"
RESTAURANT = DOMAINS / "restaurant" / "restaurant.al"
RETURN_DISH = DOMAINS / "restaurant" / "return_dish.al"
LOCKED_DOOR = DOMAINS / "restaurant" / "locked_door.al"


@pytest.fixture(scope="module")
def large_blocks(tmp_path_factory) -> Path:
    """30 blocks: `alc plan --max-steps 60` grounds and solves for well over 10 s."""
    path = tmp_path_factory.mktemp("blocks") / "b30.al"
    path.write_text(blocks_scenario(30, 1), encoding="utf-8")
    return path


def _past() -> float:
    return time.monotonic() - 1


# --- 7. the time limit -------------------------------------------------------------------

def test_time_limit_is_an_exception_of_the_solving_family():
    assert issubclass(TimeLimit, Unfinished) and issubclass(solve.SolveError, Unfinished)
    assert not issubclass(TimeLimit, solve.SolveError)


def test_plan_is_cancelled_at_its_deadline(large_blocks):
    compiled = compile_files(BLOCKS, large_blocks)
    started = time.monotonic()
    with pytest.raises(TimeLimit):
        plan_scenario(compiled, 60, deadline=started + 1.0)
    assert time.monotonic() - started < 6


def test_a_deadline_that_has_passed_stops_every_solving_call():
    compiled = compile_files(RESTAURANT, LOCKED_DOOR)
    diagnostics = Diagnostics()
    literal = parse_literal("is_open(d2)", "<query>", diagnostics)
    calls = [lambda: plan_scenario(compiled, 5, deadline=_past()),
             lambda: explain(compiled, deadline=_past()),
             lambda: query(compiled, literal, None, deadline=_past()),
             lambda: history_session(compiled, deadline=_past()),
             lambda: Session(compiled.programs(), deadline=_past()),
             lambda: lint_paths([RESTAURANT], deadline=_past())]
    for call in calls:
        with pytest.raises(TimeLimit):
            call()


def test_a_far_deadline_changes_no_plan():
    compiled = compile_files(RESTAURANT, RETURN_DISH)
    without = plan_scenario(compiled, 8, all_plans=True)
    within = plan_scenario(compiled, 8, all_plans=True, deadline=time.monotonic() + 600)
    assert within.plans == without.plans and within.length == without.length == 5


def test_the_runtime_honours_a_deadline(tmp_path):
    from alc import runtime
    from alc.runtime.transition import answer_sets

    compiled = compile_files(RESTAURANT, RETURN_DISH)
    (tmp_path / "restaurant.lp").write_text(compiled.domain.text, encoding="utf-8")
    (tmp_path / "return_dish.lp").write_text(compiled.scenario.text, encoding="utf-8")
    (tmp_path / "restaurant.json").write_text(compiled.manifest_text(), encoding="utf-8")
    manifest = runtime.load(tmp_path / "restaurant.json")
    move = [("move(rob1,a2)", 0)]
    assert runtime.from_history(manifest, move, deadline=time.monotonic() + 600)
    calls = [lambda: answer_sets(manifest, move, deadline=_past()),
             lambda: runtime.from_history(manifest, move, deadline=_past()),
             lambda: runtime.from_states(manifest, [], ["move(rob1,a2)"], [], deadline=_past()),
             lambda: runtime.accepts(manifest, move, [], deadline=_past())]
    for call in calls:
        with pytest.raises(TimeLimit):
            call()


def test_solve_imports_no_compiler_front_end():
    """The runtime uses alc.solve (TimeLimit, its deadline helpers) and never imports
    the front end."""
    from alc.lower import OCCURS

    assert solve.OCCURS == OCCURS
    script = ("import sys, alc.solve\n"
              "front = {'lark', 'jinja2', 'alc.parse', 'alc.check', 'alc.lower', 'alc.emit'}\n"
              "assert not [m for m in sys.modules if m in front or m.split('.')[0] in front]\n")
    result = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, cwd=ROOT)
    assert result.returncode == 0, result.stderr
