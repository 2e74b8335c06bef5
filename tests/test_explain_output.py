"""What `alc explain` and `alc query` print: the text shows every explanation the
JSON lists, a history nothing explains is one JSON document, a static is asked
without a step and an open static's answer says that nothing concludes it."""

import json

import pytest
from typer.testing import CliRunner

from alc.cli import app
from helpers import TEXTBOOK, dedent

runner = CliRunner()

# Either default may give way to the constraint: two answer sets, nothing unexpected.
TWO_DEFAULTS = """
sorts
  thing.
objects
  a : thing.
fluents
  basic p(thing).
  basic q(thing).
actions
  exogenous zap(thing).
laws
  false if p(X), q(X).
  zap(X) causes -q(X).
defaults
  dp: initially p(X) if thing(X).
  dq: initially q(X) if thing(X).
"""

# A CR rule or a default that gives way: two explanations of equal cost.
RULE_OR_DEFAULT = """
sorts
  thing.
objects
  a : thing.
statics
  ok.
fluents
  basic p(thing).
laws
  r1: ok :+ .
  false if -ok, p(X).
defaults
  dp: initially p(X) if thing(X).
"""


def files(tmp_path, domain, scenario="% nothing\n"):
    (tmp_path / "d.al").write_text(dedent(domain), encoding="utf-8")
    (tmp_path / "s.al").write_text(dedent(scenario), encoding="utf-8")
    return tmp_path / "d.al", tmp_path / "s.al"


def run(*args):
    result = runner.invoke(app, [str(a) for a in args])
    assert result.exception is None or isinstance(result.exception, SystemExit), result.exception
    return result


def both(*args):
    """The text and the JSON of one command."""
    return run(*args), json.loads(run(*args, "--format", "json").stdout)


def test_a_consistent_history_lists_each_alternative_set_of_defaults(tmp_path):
    text, data = both("explain", *files(tmp_path, TWO_DEFAULTS))
    assert data["status"] == "consistent" and len(data["explanations"]) == 2
    assert text.exit_code == 0
    lines = text.stdout.splitlines()
    assert "consistent, with 2 alternative sets" in lines[0]
    assert lines[1:] == ["  1. dp does not hold (-p(a))", "  2. dq does not hold (-q(a))"]


def test_one_default_that_gives_way_is_a_note(tmp_path):
    text, data = both("explain", *files(tmp_path, TWO_DEFAULTS, "history\n  obs(q(a), false, 1).\n"))
    assert data["status"] == "consistent" and len(data["explanations"]) == 1
    assert text.stdout.splitlines() == ["the history up to step 1 is consistent: nothing to explain",
                                        "defaults that do not hold: dq (-q(a))"]


def test_an_explanation_made_of_a_default_says_which(tmp_path):
    text, data = both("explain", *files(tmp_path, RULE_OR_DEFAULT))
    assert data["status"] == "explained" and len(data["explanations"]) == 2
    lines = text.stdout.splitlines()
    assert lines[1:] == ["  1. dp does not hold (-p(a))", "  2. ok (by r1)"]
    assert "nothing unexpected" not in text.stdout


def test_every_explanation_of_the_json_is_in_the_text(tmp_path):
    # The numbered lines of the text are the JSON's explanations, for each scenario
    # and mode.
    cases = [(TWO_DEFAULTS, "% nothing\n"), (RULE_OR_DEFAULT, "% nothing\n"),
             (TWO_DEFAULTS, "history\n  obs(q(a), false, 1).\n")]
    for domain, scenario in cases:
        for extra in ((), ("--all",)):
            text, data = both("explain", *files(tmp_path, domain, scenario), *extra)
            numbered = [line for line in text.stdout.splitlines() if line.startswith("  ")]
            expected = len(data["explanations"]) if len(data["explanations"]) > 1 or data["status"] != "consistent" else 0
            assert len(numbered) == expected, (domain, scenario, extra, text.stdout)


def test_an_unexplainable_history_is_one_json_document(tmp_path):
    domain, scenario = files(tmp_path, TWO_DEFAULTS, "initially\n  -q(a).\nhistory\n  obs(q(a), true, 0).\n")
    result = run("explain", domain, scenario, "--format", "json")
    assert result.exit_code == 1
    data = json.loads(result.stdout)
    assert data["status"] == "unexplainable" and data["explanations"] == []
    assert data["conflicts"] == [{"path": str(scenario), "line": 2, "column": 3, "end_line": 2, "end_column": 9}]
    text = run("explain", domain, scenario)
    assert text.exit_code == 1 and f"{scenario}:2:3: P102" in text.stderr


def test_a_step_for_a_static_is_refused_where_the_literal_stands():
    result = run("query", TEXTBOOK / "tweety.al", TEXTBOOK / "empty.al", "flies(sam)", "--at", "2",
                 "--format", "json")
    assert result.exit_code == 1
    [diagnostic] = json.loads(result.stdout)
    assert diagnostic["code"] == "H105" and diagnostic["filename"] == "<query>"


@pytest.mark.parametrize("literal, answer, note", [
    ("flies(pat)", "unknown", "neither it nor its complement follows"),
    ("flies(sam)", "true", None),
    ("flies(tweety)", "false", None),
])
def test_an_open_static_reads_as_open(literal, answer, note):
    text, data = both("query", TEXTBOOK / "tweety.al", TEXTBOOK / "empty.al", literal)
    assert data["answer"] == answer and data["step"] is None
    lines = text.stdout.splitlines()
    assert lines[0] == f"{literal}: {answer}"
    assert (lines[1:] == []) if note is None else (note in lines[1])
