"""Bounds on what one input may cost (docs/security.md): the time limit, Ctrl-C,
inputs that explode, integers that overflow, and nesting too deep to recurse on."""

from __future__ import annotations

import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from typer.testing import CliRunner

from alc import solve
from alc.cli import app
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
runner = CliRunner()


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


@pytest.mark.parametrize("command, limit", [
    (["plan", str(BLOCKS), "LARGE", "--max-steps", "60"], "1"),
    (["explain", str(RESTAURANT), str(LOCKED_DOOR)], "0"),
    (["query", str(RESTAURANT), str(LOCKED_DOOR), "is_open(d2)"], "0"),
    (["lint", str(RESTAURANT)], "0"),
])
def test_every_solving_command_takes_a_time_limit(command, limit, large_blocks):
    command = [str(large_blocks) if part == "LARGE" else part for part in command]
    started = time.monotonic()
    result = runner.invoke(app, command + ["--time-limit", limit])
    assert result.exit_code == 3, result.output
    assert "time limit" in result.output and "Traceback" not in result.output
    assert time.monotonic() - started < 8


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


# --- 8. Ctrl-C -----------------------------------------------------------------------------

def _interrupt(arguments: list[str], after: float) -> tuple[subprocess.CompletedProcess, float, bool]:
    process = subprocess.Popen([sys.executable, "-m", "alc", *arguments], cwd=ROOT,
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    time.sleep(after)
    running = process.poll() is None
    sent = time.monotonic()
    process.send_signal(signal.SIGINT)
    try:
        out, err = process.communicate(timeout=20)
    except subprocess.TimeoutExpired:
        process.kill()
        out, err = process.communicate()
    waited = time.monotonic() - sent
    return subprocess.CompletedProcess(process.args, process.returncode, out, err), waited, running


def test_ctrl_c_while_solving_ends_at_once(large_blocks):
    done, waited, running = _interrupt(["plan", str(BLOCKS), str(large_blocks), "--max-steps", "60"], 3.0)
    assert running, "the plan ended before the signal: the instance is too small for this test"
    assert done.returncode == 130, done.stderr
    assert waited < 2.0
    assert "Traceback" not in done.stderr and done.stderr.strip().count("\n") == 0


@pytest.mark.parametrize("after", [0.2, 0.3, 0.4, 0.5])
def test_ctrl_c_during_start_up_prints_no_traceback(after):
    """From 0.2 s on (Python itself starts before alc can hear the signal), while
    typer and Lark are imported, the domain compiled, and the plan found."""
    done, waited, running = _interrupt(["plan", str(RESTAURANT), str(RETURN_DISH)], after)
    if not running:
        pytest.skip("the plan ended before the signal")
    assert done.returncode == 130, done.stderr
    assert "Traceback" not in done.stderr and "KeyboardInterrupt" not in done.stderr
