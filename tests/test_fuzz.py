"""A fuzz campaign through the `alc` command: shipped domains and scenarios with
random edits, through `compile`, `lint`, `explain`, `query` and `plan`.

Whatever the text, a command ends with a result (exit 0) or with diagnostics or
no plan (exit 1): never an internal error (exit 2), never a traceback. Every
diagnostic has a registered code, and those about the text (S, C and H codes)
say where. Every plan found is replayed: written as `hpd` records into a copy of
the scenario, after which the history must be consistent and the goal hold at
its end, so that `alc plan` finds the empty plan.

    ALC_FUZZ_EXAMPLES=500 pytest tests/test_fuzz.py     # a longer campaign
"""

from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

from alc.cli import app
from alc.diagnostics import CODES

from helpers import BLOCKS, EDIT_KINDS, RESTAURANT, TEXTBOOK, edit_tokens, mutate

EXAMPLES = int(os.environ.get("ALC_FUZZ_EXAMPLES", "12"))
MAX_STEPS = 4   # plans and lint's W501 look no further: a mutated domain may plan slowly
PAIRS = [(RESTAURANT, RESTAURANT.parent / "return_dish.al"),
         (RESTAURANT, RESTAURANT.parent / "locked_door.al"),
         (RESTAURANT, RESTAURANT.parent / "scene_far.al"),
         (BLOCKS, BLOCKS.parent / "sussman.al"),
         (TEXTBOOK / "circuit.al", TEXTBOOK / "dark_bulb.al"),
         (TEXTBOOK / "tweety.al", TEXTBOOK / "empty.al")]
QUERIES = {"restaurant": "is_open(d2)", "blocks": "on(a, tab)", "circuit": "lit(b1)",
           "tweety": "flies(tweety)"}


def run(*args) -> tuple[int, str]:
    """Run `alc` in process; the exit code and stdout, once the run is known to
    have ended as alc means a run to end."""
    result = CliRunner().invoke(app, [str(a) for a in args])
    where = " ".join(str(a) for a in args)
    assert result.exception is None or isinstance(result.exception, SystemExit), \
        f"alc {where}: {result.exception!r}"
    assert "Traceback" not in result.output and "internal error" not in result.output, where
    assert result.exit_code in (0, 1), f"alc {where}: exit {result.exit_code}\n{result.output}"
    return result.exit_code, result.stdout


def located(stdout: str, texts: dict[str, str]) -> list[dict]:
    """The diagnostics a `--format json` run printed, each checked: a registered
    code, and a place in its file for those about the text."""
    found = json.loads(stdout)
    assert isinstance(found, list)
    for diagnostic in found:
        assert diagnostic["code"] in CODES, diagnostic
        if diagnostic["code"][0] in "SCH":
            assert diagnostic["filename"] in texts, diagnostic
            lines = texts[diagnostic["filename"]].split("\n")
            row, column = diagnostic["location"]["row"], diagnostic["location"]["column"]
            assert 1 <= row <= len(lines) and column >= 1, diagnostic
    return found


def replay(domain: Path, scenario: Path, plan: list[dict]) -> None:
    """Write the plan into a copy of the scenario as its history, and see the goal
    reached: the copy plans to the empty plan."""
    records = "".join(f"  hpd({action}, {step['step']}).\n" for step in plan for action in step["actions"])
    copy = scenario.with_name(scenario.stem + "_replayed.al")
    copy.write_text(scenario.read_text(encoding="utf-8") + "\nhistory\n" + records, encoding="utf-8")
    code, stdout = run("plan", domain, copy, "--max-steps", 0, "--format", "json")
    assert code == 0, f"the plan does not reach the goal, or breaks the history:\n{records}\n{stdout}"
    result = json.loads(stdout)
    assert result["status"] == "found" and result["length"] == 0, result


def campaign(domain: Path, scenario: Path) -> None:
    """Every command on one pair of files."""
    texts = {str(domain): domain.read_text(encoding="utf-8"),
             str(scenario): scenario.read_text(encoding="utf-8")}
    out = domain.parent / "out"
    for args in (["compile", domain, scenario, "-o", out],
                 ["lint", domain, scenario, "--max-steps", MAX_STEPS],
                 ["explain", domain, scenario],
                 ["query", domain, scenario, QUERIES.get(domain.stem, "a")]):
        code, stdout = run(*args, "--format", "json")
        if code == 1 and stdout.lstrip().startswith("["):
            located(stdout, dict(texts, **{"<query>": args[-1]}))
    code, stdout = run("plan", domain, scenario, "--max-steps", MAX_STEPS, "--format", "json")
    if code == 1 and stdout.lstrip().startswith("["):
        located(stdout, texts)
    elif code == 0:
        result = json.loads(stdout)
        assert result["status"] == "found"
        replay(domain, scenario, result["plan"])


@pytest.mark.parametrize("pair", [p for p in PAIRS if "goal" in p[1].read_text(encoding="utf-8")],
                         ids=lambda p: p[1].stem)
def test_shipped_plans_replay_to_the_goal(pair, tmp_path):
    domain, scenario = (tmp_path / p.name for p in pair)
    for original, copy in zip(pair, (domain, scenario)):
        copy.write_text(original.read_text(encoding="utf-8"), encoding="utf-8")
    code, stdout = run("plan", domain, scenario, "--format", "json")
    assert code == 0
    replay(domain, scenario, json.loads(stdout)["plan"])


edits = st.lists(st.tuples(st.sampled_from(EDIT_KINDS), st.floats(0, 1),
                           st.sampled_from(edit_tokens() + list("aX0_(.")), st.integers(1, 12),
                           st.booleans()),
                 min_size=1, max_size=3)


@settings(max_examples=EXAMPLES, deadline=None, derandomize="ALC_FUZZ_EXAMPLES" not in os.environ,
          suppress_health_check=[HealthCheck.too_slow])
@given(pair=st.sampled_from(PAIRS), changes=edits)
def test_mutated_files_get_results_or_located_diagnostics(pair, changes):
    texts = [p.read_text(encoding="utf-8") for p in pair]
    for kind, where, token, length, in_scenario in changes:
        texts[in_scenario] = mutate(texts[in_scenario], kind, where, token, length)
    with tempfile.TemporaryDirectory() as folder:
        domain, scenario = (Path(folder) / p.name for p in pair)
        domain.write_text(texts[0], encoding="utf-8")
        scenario.write_text(texts[1], encoding="utf-8")
        campaign(domain, scenario)
