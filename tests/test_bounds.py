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


def _watching(pid: int, limit: float = 10.0) -> bool:
    """Whether the process has started alc's watcher thread (a second task), which
    it does first, before it imports typer and Lark."""
    ends = time.monotonic() + limit
    while time.monotonic() < ends:
        try:
            if len(list(Path(f"/proc/{pid}/task").iterdir())) >= 2:
                return True
        except FileNotFoundError:
            return False
        time.sleep(0.005)
    return False


@pytest.mark.skipif(not Path("/proc/self/task").is_dir(), reason="reads /proc")
@pytest.mark.parametrize("after", [0.0, 0.1, 0.2, 0.3])
def test_ctrl_c_during_start_up_prints_no_traceback(after):
    """From the moment alc can hear the signal (Python itself starts before), while
    typer and Lark are imported (about 0.6 s), the domain compiled, and the plan found."""
    process = subprocess.Popen([sys.executable, "-m", "alc", "plan", str(RESTAURANT), str(RETURN_DISH)],
                               cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    watching = _watching(process.pid)
    time.sleep(after)
    running = process.poll() is None
    process.send_signal(signal.SIGINT)
    try:
        _, err = process.communicate(timeout=20)
    except subprocess.TimeoutExpired:
        process.kill()
        _, err = process.communicate()
    assert watching, "alc started no watcher"
    if not running:
        pytest.skip("the plan ended before the signal")
    assert process.returncode == 130, err
    assert "Traceback" not in err and "KeyboardInterrupt" not in err


# --- 9. inputs that explode ----------------------------------------------------------------

COUNTER = """\
sorts
  num = 0..4.
  thing.
objects
  a : thing.
fluents
  basic g(num).
actions
  agent act(thing, num).
laws
"""


def _codes(domain: str, scenario: str | None = None):
    from tests.helpers import check_text, located

    return located(check_text(domain, scenario)[1])


def test_a_step_beyond_the_bound_is_located():
    scenario = "history\n  obs(g(1), true, 3).\n  hpd(act(a, 1), 1000000000).\n  obs(g(2), true, 1001).\n"
    from alc.check import MAX_STEPS
    from tests.helpers import at

    assert MAX_STEPS == 1000
    assert _codes(COUNTER + "  act(X, M) causes g(M).\n", scenario) == [
        ("H103", "scenario.al", *at(scenario, "hpd(act(a, 1), 1000000000)")),
        ("H103", "scenario.al", *at(scenario, "obs(g(2), true, 1001)"))]


def _limit_memory() -> None:
    import resource

    resource.setrlimit(resource.RLIMIT_AS, (2 ** 31, 2 ** 31))


def test_a_step_of_a_billion_ends_at_once(tmp_path):
    # In a process of its own, with 2 GB of memory: it once ran until the machine's ran out.
    (tmp_path / "far.al").write_text("initially\n  -is_open(d2).\nhistory\n  obs(is_open(d2), false, 1000000000).\n")
    result = subprocess.run([sys.executable, "-m", "alc", "explain", str(RESTAURANT), str(tmp_path / "far.al"),
                             "--time-limit", "20"], capture_output=True, text=True, cwd=ROOT, timeout=60,
                            preexec_fn=_limit_memory)
    assert result.returncode == 1 and "far.al:4:3: H103" in result.stderr, result.stderr


def test_max_steps_is_bounded_on_the_command_line():
    for command in (["plan", str(RESTAURANT), str(RETURN_DISH)], ["lint", str(RESTAURANT)]):
        result = runner.invoke(app, command + ["--max-steps", "1000000"])
        assert result.exit_code == 2 and "--max-steps" in result.output


def test_max_steps_in_a_pyproject_is_bounded_and_located(tmp_path):
    (tmp_path / "pyproject.toml").write_text('[tool.alc.lint]\nselect = ["W"]\nmax-steps = 1000000\n')
    (tmp_path / "d.al").write_text(COUNTER + "  act(X, M) causes g(M).\n")
    started = time.monotonic()
    result = runner.invoke(app, ["lint", str(tmp_path / "d.al")])
    assert result.exit_code == 2 and "pyproject.toml:3:1: L101" in result.output, result.output
    assert time.monotonic() - started < 10


def test_a_literal_written_twice_in_a_body_is_one_condition():
    from alc.pipeline import build

    body = ", ".join(["-g(M)"] * 400)
    from tests.helpers import check_text

    model, diagnostics = check_text(COUNTER + f"  act(X, M) causes g(M) if {body}.\n")
    assert not diagnostics.items
    text = build(model, {"domain.al": COUNTER}).domain.text
    [rule] = [line for line in text.splitlines() if "alc_occurs_act(" in line and ":-" in line
              and line.startswith("alc_holds_g(")]
    assert rule.count("-alc_holds_g(") + rule.count("not alc_holds_g(") == 1, rule


# --- 10. integer overflow -------------------------------------------------------------------

def test_arithmetic_that_can_leave_32_bits_is_located():
    laws = ("  act(X, M) causes g(N) if N = M*1073741824+1.\n"      # 4 * 2^30 = 2^32
            "  act(X, M) causes g(N) if N = M*536870911+1.\n"       # within: 2147483644 + 1
            "  act(X, M) causes g(N) if N = 0 - M*1073741824 - 1.\n"  # -2^32 - 1
            "  act(X, M) causes g(N) if N = M + 2147483644.\n")     # 2147483648
    domain = COUNTER + laws
    from tests.helpers import at

    # At the first operation that leaves the range, once a term.
    assert _codes(domain) == [("C139", "domain.al", *at(domain, "M*1073741824+1")),
                              ("C139", "domain.al", *at(domain, "M*1073741824 - 1")),
                              ("C139", "domain.al", *at(domain, "M + 2147483644"))]


def test_the_overflowing_plan_is_refused(tmp_path):
    (tmp_path / "d.al").write_text(COUNTER + "  act(X, M) causes g(N) if N = M*1073741824+1.\n")
    (tmp_path / "s.al").write_text("initially\n  -g(1).\ngoal\n  g(1).\n")
    result = runner.invoke(app, ["plan", str(tmp_path / "d.al"), str(tmp_path / "s.al"), "--all"])
    assert result.exit_code == 1 and "d.al:11:32: C139" in result.output and "act(a,4)" not in result.output


# --- 11. nesting too deep to recurse on ----------------------------------------------------

def test_a_sum_of_a_thousand_terms_is_located(tmp_path):
    sum_ = "+".join(["M"] * 1000)
    domain = COUNTER + f"  act(X, M) causes g(N) if N = {sum_}.\n"
    from tests.helpers import at

    assert _codes(domain) == [("C138", "domain.al", *at(domain, sum_))]
    (tmp_path / "d.al").write_text(domain)
    result = runner.invoke(app, ["lint", str(tmp_path / "d.al")])
    assert result.exit_code == 1 and "d.al:11:32: C138" in result.output, result.output


def test_a_chain_of_a_thousand_sorts_compiles(tmp_path):
    chain = "".join(f"  s{i + 1} :: s{i}.\n" for i in range(1000))
    domain = ("sorts\n  s0.\n" + chain + "objects\n  a : s1000.\nfluents\n  basic f(s0).\n"
              "actions\n  agent act(s0).\nlaws\n  act(X) causes f(X).\n")
    (tmp_path / "d.al").write_text(domain)
    result = runner.invoke(app, ["compile", str(tmp_path / "d.al"), "-o", str(tmp_path / "out")])
    assert result.exit_code == 0, result.output
    cycle = domain.replace("  s0.\n", "  s0 :: s1000.\n")
    (tmp_path / "c.al").write_text(cycle)
    result = runner.invoke(app, ["compile", str(tmp_path / "c.al"), "-o", str(tmp_path / "out")])
    assert result.exit_code == 1 and "C130" in result.output and "internal error" not in result.output


@pytest.mark.parametrize("name, text, where", [
    ("deep.json", '{"commit_threshold": ' + "[" * 3000 + "]" * 3000 + "}", "1:85"),
    ("digits.json", '{"commit_threshold": ' + "9" * 5000 + "}", "1:22"),
    ("deep.toml", "commit_threshold = 0.9\nx = " + "[" * 3000 + "]" * 3000 + "\n", "2:69"),
    ("digits.toml", "commit_threshold = " + "9" * 5000 + "\n", "1:20"),
])
def test_a_calibration_too_deep_or_too_long_is_located(tmp_path, name, text, where):
    (tmp_path / name).write_text(text)
    result = runner.invoke(app, ["schema", str(RESTAURANT), "--calibration", str(tmp_path / name)])
    assert result.exit_code == 1 and f"{name}:{where}: R101" in result.output, result.output


@pytest.mark.parametrize("text, where", [
    ("tool = 5\n", "1:1"),
    ("[project]\nname = 'x'\nx = " + "[" * 3000 + "]" * 3000 + "\n", "3:69"),
    ("[tool.alc.lint]\nmax-steps = " + "9" * 5000 + "\n", "2:13"),
])
def test_a_pyproject_above_a_clean_folder_is_located(tmp_path, text, where):
    (tmp_path / "pyproject.toml").write_text(text)
    folder = tmp_path / "domains"
    folder.mkdir()
    (folder / "d.al").write_text(COUNTER + "  act(X, M) causes g(M).\n")
    result = runner.invoke(app, ["lint", str(folder)])
    assert result.exit_code == 2, result.output
    assert f"pyproject.toml:{where}: L101" in result.output and "internal error" not in result.output
