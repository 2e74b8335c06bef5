"""`alc lint` (alc/lint/): each rule fires on its example in docs/lint.md and is
quiet on the fixed one and on the shipped domains; spans of a few; discovery of
domains and scenarios; configuration; the three formats and the exit codes; the
in-memory API the language server calls."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
from typer.testing import CliRunner

from alc.cli import app
from alc.diagnostics import CODES, Diagnostics
from alc.lint import LintConfig, lint_paths, lint_source
from alc.lint.config import ConfigError, load_config
from alc.lint.registry import LINT_RULES

from bench.gen import domain as generated_domain
from helpers import BLOCKS, DOMAINS, INTERFACE, ROOT, SHIPPED, at, dedent, literals_naming_a_fluent, write

DOCS = ROOT / "docs" / "lint.md"
LINT_CODES = [rule.code for rule in LINT_RULES]
SECTION = re.compile(r"^### (W\d{3}) ([a-z-]+)\n(.*?)(?=^### |\Z)", re.S | re.M)
BLOCK = re.compile(r"^```(al(?: scenario)?)\n(.*?)^```", re.S | re.M)

SWITCH = """
    sorts
      switch.

    objects
      s1 : switch.

    fluents
      basic on(switch).

    actions
      agent flip(switch).

    laws
      flip(S) causes on(S) if -on(S).
      flip(S) causes -on(S) if on(S).
"""


def run(*args):
    result = CliRunner().invoke(app, ["lint", *[str(a) for a in args]])
    assert "Traceback" not in result.output
    if result.exception is not None:
        assert isinstance(result.exception, SystemExit), repr(result.exception)
    return result


def codes(diagnostics) -> list[str]:
    return [d.code for d in diagnostics]


def located(diagnostics) -> list[tuple[str, str, int, int]]:
    return [(d.code, Path(d.span.path).name, d.span.line, d.span.column) for d in diagnostics]


def lint_folder(folder: Path, domain: str | None, scenario: str | None = None, **config):
    if domain is not None:
        write(folder, "domain.al", domain)
    if scenario is not None:
        write(folder, "scenario.al", scenario)
    return lint_paths([folder], LintConfig(**config))


# --- the documented rules -----------------------------------------------------

def documented() -> dict[str, tuple[str, list, list]]:
    """code -> (name, example blocks, fixed blocks); each block (kind, text)."""
    out = {}
    for code, name, body in SECTION.findall(DOCS.read_text(encoding="utf-8")):
        example, _, fixed = body.partition("**How to fix.**")
        out[code] = (name, BLOCK.findall(example), BLOCK.findall(fixed))
    return out


def write_blocks(folder: Path, blocks) -> None:
    folder.mkdir()
    for kind, text in blocks:
        (folder / ("scenario.al" if kind == "al scenario" else "domain.al")).write_text(text, encoding="utf-8")


def test_every_rule_is_registered_and_documented():
    docs = documented()
    assert list(docs) == LINT_CODES
    for rule in LINT_RULES:
        assert CODES[rule.code] is rule and rule.severity == "warning"
        name, example, _ = docs[rule.code]
        assert name == rule.name and example, rule.code
    text = DOCS.read_text(encoding="utf-8")
    for rule in LINT_RULES:
        section = text[text.index(f"### {rule.code} "):]
        section = section[:section.find("\n### ", 1) if "\n### " in section[1:] else None]
        for heading in ("**What it does.**", "**Why it matters.**", "**Example.**", "**How to fix.**"):
            assert heading in section, (rule.code, heading)
        assert f"| {rule.code} | {rule.name} |" in text


@pytest.mark.parametrize("code", LINT_CODES)
def test_rule_fires_on_its_example(code, tmp_path):
    _, example, _ = documented()[code]
    write_blocks(tmp_path / "example", example)
    found = lint_paths([tmp_path / "example"])
    assert code in codes(found), [(d.code, d.message) for d in found]


@pytest.mark.parametrize("code", LINT_CODES)
def test_rule_is_quiet_on_the_fixed_example(code, tmp_path):
    _, _, fixed = documented()[code]
    assert fixed, f"{code} has no fixed example"
    write_blocks(tmp_path / "fixed", fixed)
    found = lint_paths([tmp_path / "fixed"])
    assert found == [], [(d.code, d.message) for d in found]


def test_shipped_domains_are_clean():
    assert lint_paths([DOMAINS]) == []


def test_cli_on_shipped_domains_exits_0():
    result = run(DOMAINS)
    assert result.exit_code == 0, result.output
    assert "all clean" in result.stdout


# --- spans and messages of some rules ------------------------------------------

def test_declaration_rules_point_at_the_name(tmp_path):
    domain = SWITCH.replace("  switch.\n", "  switch.\n      ghost.\n").replace(
        "basic on(switch).", "basic on(switch).\n      basic spare(switch).")
    found = lint_folder(tmp_path, domain)
    assert located(found) == [("W101", "domain.al", *at(domain, "ghost")),
                              ("W103", "domain.al", *at(domain, "spare"))]


def test_conflicting_effects_names_both_laws(tmp_path):
    domain = SWITCH.replace("flip(S) causes on(S) if -on(S).", "flip(S) causes on(S).")
    found = lint_folder(tmp_path, domain)
    assert located(found) == [("W201", "domain.al", *at(domain, "flip(S) causes -on(S)"))]
    assert "line 14" in found[0].message and "`flip(S)`" in found[0].message


def test_conflict_excluded_by_state_is_not_reported(tmp_path):
    # The bodies are compatible on their face, but no state has both: a state
    # constraint makes `jammed` imply `on`.
    domain = SWITCH.replace("basic on(switch).", "basic on(switch).\n      basic jammed(switch).").replace(
        "flip(S) causes on(S) if -on(S).",
        "flip(S) causes on(S) if jammed(S).\n      on(S) if jammed(S).\n      flip(S) causes -jammed(S).")
    found = lint_folder(tmp_path, domain.replace("flip(S) causes -on(S) if on(S).",
                                                 "flip(S) causes -on(S) if -on(S)."))
    assert "W201" not in codes(found)


def test_singleton_variable_is_allowed_where_it_reads_some_or_any(tmp_path):
    domain = SWITCH.replace("basic on(switch).", "basic on(switch).\n      defined any_on.").replace(
        "flip(S) causes -on(S) if on(S).",
        "flip(S) causes -on(S) if on(S).\n      any_on if on(X).\n      impossible flip(S) if on(T), -on(T).")
    found = lint_folder(tmp_path, domain)
    assert "W202" not in codes(found)


def test_singleton_variable_in_a_head(tmp_path):
    domain = SWITCH.replace("basic on(switch).", "basic on(switch).\n      defined lit(switch).").replace(
        "flip(S) causes -on(S) if on(S).", "flip(S) causes -on(S) if on(S).\n      lit(L) if on(s1).")
    found = lint_folder(tmp_path, domain)
    assert located(found) == [("W202", "domain.al", *at(domain, "L) if"))]
    assert "only in the head" in found[0].message


def test_unsatisfiable_constraints_name_each_culprit(tmp_path):
    _, example, _ = documented()["W302"]
    write_blocks(tmp_path / "d", example)
    found = [d for d in lint_paths([tmp_path / "d"]) if d.code == "W302"]
    text = example[0][1]
    lines = {d.span.line for d in found}
    # One of the three laws suffices; which one clingo drops is its choice.
    candidates = {at("\n" + text, needle)[0] - 1 for needle in
                  ("jammed(S) if on(S)", "jammed(S) if -on(S)", "false if jammed(S)")}
    assert len(found) == 1 and lines <= candidates


def test_no_plan_points_at_the_culprit(tmp_path):
    scenario = """
        initially
          on(s1).

        goal
          -on(s1).
    """
    domain = SWITCH.replace("flip(S) causes -on(S) if on(S).", "")
    found = lint_folder(tmp_path, domain, scenario)
    plan = [d for d in found if d.code == "W501"]
    assert plan, found
    # Dropping the initial fact or the goal literal lets a plan exist.
    assert {(Path(d.span.path).name, d.span.line) for d in plan} <= {("scenario.al", 2), ("scenario.al", 5)}
    assert "no plan of at most 12 steps" in plan[0].message


BLAMED = {
    # a uniqueness law, with the rules it adds at step 0 for the other values of an
    # observed one: without it, awareness may put each robot in the vault too
    "uniqueness": ("""
        fluents
          basic at(robot, place).
          basic rang.
        actions
          agent ring.
        laws
          ring causes rang.
          -at(R, P2) if at(R, P1), P1 != P2.
    """, "initially\n  at(r1, home). at(r2, home).\ngoal\n  at(r1, vault), at(r2, vault).\n"),
    # an executability condition on statics, with the actions it leaves out of the
    # planning choice
    "static": ("""
        statics
          forbidden(place).
        fluents
          basic visited(robot, place).
        actions
          agent go(robot, place).
        laws
          forbidden(vault).
          go(R, P) causes visited(R, P).
          impossible go(R, P) if forbidden(P).
    """, "initially\n  -visited(r1, vault). -visited(r2, vault).\ngoal\n  visited(r1, vault), visited(r2, vault).\n"),
}


@pytest.mark.parametrize("kind", sorted(BLAMED))
def test_no_plan_blames_the_one_law_whose_rules_all_go_with_it(tmp_path, kind):
    # Dropping a law drops every rule lowered from it, in whichever part: else the
    # law alone would not let a plan exist, and two records or goal literals would
    # be blamed instead.
    laws, scenario = BLAMED[kind]
    domain = "sorts\n  robot. place.\nobjects\n  r1, r2 : robot.\n  home, vault : place.\n" + dedent(laws)
    law = next(number for number, line in enumerate(domain.splitlines(), start=1)
               if line.strip().startswith(("-at(", "impossible")))
    found = [d for d in lint_folder(tmp_path, domain, scenario) if d.code == "W501"]
    assert [(Path(d.span.path).name, d.span.line) for d in found] == [("domain.al", law)], found


def test_no_plan_blames_an_executability_condition_that_is_a_precondition_of_the_choice(tmp_path):
    # alc.lower._required makes `-open(R)`'s condition a condition of the planning
    # choice; a relaxation that drops the law must choose without it, else the law
    # could never be the culprit and a record and the goal were blamed instead.
    domain = """
        sorts
          room.
        fluents
          basic at(room).
          basic open(room).
        actions
          agent go(room).
        laws
          go(R) causes at(R).
          -at(R2) if at(R1), R1 != R2.
          impossible go(R) if -open(R).
    """
    scenario = ("objects\n  r1, r2 : room.\ninitially\n  at(r1).\n  -at(r2).\n  -open(r2).\n  open(r1).\n"
                "history\n  obs(open(r2), false, 0).\n  obs(at(r2), false, 0).\ngoal\n  at(r2), -at(r1).\n")
    law = next(n for n, line in enumerate(dedent(domain).splitlines(), start=1) if "impossible" in line)
    found = [d for d in lint_folder(tmp_path, dedent(domain), scenario) if d.code == "W501"]
    assert [(Path(d.span.path).name, d.span.line) for d in found] == [("domain.al", law)], found


def test_no_plan_does_not_blame_a_causal_law_whose_removal_leaves_no_plan(tmp_path):
    # The keyed uniqueness law's alc_moved rule comes from the causal law too: with
    # the causal law dropped, go no longer stops the old location's inertia, and
    # no plan exists (so the causal law is not the culprit). Before, the rule stayed
    # behind, go made the robot be nowhere, and the causal law was blamed.
    domain = """
        sorts
          robot. place.
        objects
          r, s : robot.
          home, hall : place.
        fluents
          basic at(robot, place).
          defined nowhere(robot).
        actions
          agent go(robot, place).
        laws
          go(R, P) causes at(R, P).
          -at(R, P2) if at(R, P1), P1 != P2.
          nowhere(R) if -at(R, home), -at(R, hall).
    """
    scenario = "initially\n  at(r, home). at(s, home).\ngoal\n  nowhere(r), nowhere(s).\n"
    found = [d for d in lint_folder(tmp_path, domain, scenario) if d.code == "W501"]
    assert found and all(Path(d.span.path).name == "scenario.al" for d in found), found


def test_a_default_that_reads_the_falsity_a_keyed_law_gives_at_step_0_can_apply(tmp_path):
    # at(r, hall) is left to a CR rule, and at(r, home) holds by default: the
    # uniqueness law (keyed) makes at(r, hall) false at step 0, so d applies
    # (`alc query ... happy --at 0` says true). Lint's probe must keep that rule.
    domain = """
        sorts
          robot. place.
        objects
          r : robot.
          home, hall : place.
        fluents
          basic at(robot, place).
          basic happy.
        actions
          agent go(robot, place).
        laws
          go(R, P) causes at(R, P).
          go(R, P) causes happy.
          -at(R, P2) if at(R, P1), P1 != P2.
          r1: initially at(R, hall) :+ robot(R).
        defaults
          d: initially happy if -at(r, hall).
          h: initially at(R, home) if robot(R).
    """
    assert "W401" not in codes(lint_folder(tmp_path, domain))


def test_max_steps_bounds_the_plan(tmp_path):
    domain = """
        sorts
          spot = 0..5.
        fluents
          basic pos(spot).
        actions
          agent step_up.
        laws
          step_up causes pos(N + 1) if pos(N), N < 5.
          -pos(M) if pos(N), spot(M), M != N.
    """
    scenario = """
        initially
          pos(0).
        goal
          pos(4).
    """
    assert "W501" in codes(lint_folder(tmp_path, domain, scenario, max_steps=3))
    assert "W501" not in codes(lint_folder(tmp_path, domain, scenario, max_steps=4))


def test_unexplainable_history_points_at_a_record(tmp_path):
    scenario = """
        initially
          -on(s1).

        history
          obs(on(s1), true, 1).
    """
    found = lint_folder(tmp_path, SWITCH, scenario)
    assert {(d.code, Path(d.span.path).name) for d in found} == {("W502", "scenario.al")}
    assert {d.span.line for d in found} <= {2, 5}


def test_blocks_is_judged_with_the_objects_of_its_instances(tmp_path):
    # Alone, blocks.al has no blocks: the sort `block` is empty, and nothing is
    # claimed about `put` or `on`; beside its instances it is clean.
    (tmp_path / "blocks.al").write_text(BLOCKS.read_text(encoding="utf-8"), encoding="utf-8")
    assert codes(lint_paths([tmp_path])) == ["W106"]
    assert lint_paths([BLOCKS]) == []


# --- the compiler's own diagnostics -----------------------------------------

def test_syntax_and_check_errors_are_reported(tmp_path):
    broken = write(tmp_path, "broken.al", SWITCH.replace("flip(S) causes on(S) if -on(S).",
                                                        "flip(S) causes on(S) :- -on(S)."))
    other = tmp_path / "other"
    other.mkdir()
    wrong = write(other, "wrong.al", SWITCH.replace("if on(S).", "if on(s9)."))
    assert codes(lint_paths([broken])) == ["S103"]
    assert codes(lint_paths([wrong])) == ["C105"]
    result = run(broken)
    assert result.exit_code == 1 and "S103" in result.stdout


def test_a_scenario_reports_errors_against_its_domain(tmp_path):
    write(tmp_path, "domain.al", SWITCH)
    write(tmp_path, "scenario.al", "initially\n  on(s9).\n")
    assert codes(lint_paths([tmp_path / "scenario.al"])) == ["C105"]


# --- files: domains and scenarios ------------------------------------------------

def test_scenario_without_domain(tmp_path):
    write(tmp_path, "lonely.al", "initially\n  on(s1).\n")
    found = lint_paths([tmp_path])
    assert located(found) == [("W503", "lonely.al", 1, 1)]
    assert "no domain file" in found[0].message


def test_domain_option_names_the_domain(tmp_path):
    domain = write(tmp_path, "switch.al", SWITCH)
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    scenario = write(elsewhere, "scene.al", "initially\n  -on(s1).\ngoal\n  on(s1).\n")
    assert lint_paths([scenario], domain=domain) == []
    result = run(scenario, "--domain", domain)
    assert result.exit_code == 0, result.output


def test_folder_of_several_domains_pairs_scenarios_that_check(tmp_path):
    # As domains/textbook: a scenario belongs to each domain it checks against.
    write(tmp_path, "switch.al", SWITCH)
    write(tmp_path, "other.al", SWITCH.replace("switch", "lamp").replace("s1", "l1"))
    write(tmp_path, "scene.al", "initially\n  -on(s1).\nhistory\n  obs(on(s1), true, 1).\n")
    found = lint_paths([tmp_path])
    assert {(d.code, Path(d.span.path).name) for d in found} == {("W502", "scene.al")}
    write(tmp_path, "scene.al", "initially\n  -on(s9).\n")
    found = lint_paths([tmp_path])
    assert codes(found) == ["W503"] and "2 domain files" in found[0].message


def test_objects_named_only_in_scenarios_are_used(tmp_path):
    domain = SWITCH.replace("objects\n      s1 : switch.\n", "")
    write(tmp_path, "domain.al", domain)
    write(tmp_path, "scene.al", "objects\n  s1 : switch.\ninitially\n  -on(s1).\n")
    assert lint_paths([tmp_path]) == []


# --- configuration ----------------------------------------------------------------

def test_select_and_ignore_take_prefixes(tmp_path):
    _, example, _ = documented()["W201"]
    write_blocks(tmp_path / "d", example)
    write(tmp_path / "d", "domain.al", example[0][1].replace("  basic on(switch).",
                                                              "  basic on(switch).\n  basic spare(switch)."))
    assert codes(lint_paths([tmp_path / "d"])) == ["W103", "W201"]
    assert codes(lint_paths([tmp_path / "d"], LintConfig(select=("W2",)))) == ["W201"]
    assert codes(lint_paths([tmp_path / "d"], LintConfig(ignore=("W2",)))) == ["W103"]
    result = run(tmp_path / "d", "--select", "W1,W2", "--ignore", "W201", "--format", "json")
    assert result.exit_code == 1
    assert [d["code"] for d in json.loads(result.stdout)] == ["W103"]
    assert run(tmp_path / "d", "--select", "W2", "--ignore", "W201").exit_code == 0


def test_pyproject_configuration(tmp_path):
    (tmp_path / "pyproject.toml").write_text(dedent("""
        [tool.alc.lint]
        ignore = ["W101"]
        max-steps = 7

        [tool.alc.lint.per-file-ignores]
        "quiet/*.al" = ["W103"]
    """), encoding="utf-8")
    loud, quiet = tmp_path / "loud", tmp_path / "quiet"
    for folder in (loud, quiet):
        folder.mkdir()
        write(folder, "d.al", SWITCH.replace("  switch.\n", "  switch.\n      ghost.\n").replace(
            "basic on(switch).", "basic on(switch).\n      basic spare(switch)."))
    config = load_config(tmp_path / "loud")
    assert config.max_steps == 7 and config.source == tmp_path / "pyproject.toml"
    assert codes(lint_paths([loud, quiet], config)) == ["W103"]
    result = run(loud, quiet, "--format", "json")
    assert [(Path(d["filename"]).parent.name, d["code"]) for d in json.loads(result.stdout)] == [("loud", "W103")]


@pytest.mark.parametrize("toml, message", [
    ('[tool.alc.lint]\nselct = ["W1"]\n', "unknown key"),
    ('[tool.alc.lint]\nselect = ["X9"]\n', "prefix of no rule"),
    ('[tool.alc.lint]\nmax-steps = -1\n', "max-steps"),
    ('[tool.alc.lint\n', "not valid TOML"),
])
def test_bad_configuration_is_a_usage_error(tmp_path, toml, message):
    (tmp_path / "pyproject.toml").write_text(toml, encoding="utf-8")
    write(tmp_path, "d.al", SWITCH)
    with pytest.raises(ConfigError, match=message):
        load_config(tmp_path)
    result = run(tmp_path / "d.al")
    assert result.exit_code == 2 and message in result.stderr


# --- formats and exit codes ------------------------------------------------------

def test_json_has_ruffs_shape(tmp_path):
    write(tmp_path, "d.al", SWITCH.replace("  switch.\n", "  switch.\n      ghost.\n"))
    result = run(tmp_path, "--format", "json")
    assert result.exit_code == 1
    (item,) = json.loads(result.stdout)
    assert set(item) >= {"code", "name", "message", "filename", "location", "end_location", "severity"}
    assert (item["code"], item["name"], item["severity"]) == ("W101", "unused-sort", "warning")
    assert item["location"] == {"row": 3, "column": 3} and item["end_location"] == {"row": 3, "column": 8}


def test_github_annotations(tmp_path):
    path = write(tmp_path, "d.al", SWITCH.replace("  switch.\n", "  switch.\n      ghost.\n"))
    result = run(path, "--format", "github")
    assert result.exit_code == 1
    assert result.stdout.strip() == (
        f"::warning title=alc (W101 unused-sort),file={path},line=3,col=3,endLine=3,endColumn=8::"
        f"{path}:3:3: W101 unused-sort: the sort `ghost` is never used: no static, fluent or action takes it, "
        "no law tests it, and no object belongs to it (help: remove it, or use it in a declaration)")


def test_text_output(tmp_path):
    path = write(tmp_path, "d.al", SWITCH.replace("  switch.\n", "  switch.\n      ghost.\n"))
    result = run(path)
    assert result.exit_code == 1
    assert result.stdout.startswith(f"{path}:3:3: warning W101 unused-sort: ")
    assert "3 |   ghost." in result.stdout and "help: remove it" in result.stdout
    assert result.stdout.rstrip().endswith("0 error(s), 1 warning(s)")


@pytest.mark.parametrize("args", [["--format", "xml"], ["--select", "Q1"], ["--ignore", "W9"]])
def test_usage_errors_exit_2(args):
    result = run(DOMAINS, *args)
    assert result.exit_code == 2


def test_missing_path_exits_2(tmp_path):
    assert run(tmp_path / "nowhere.al").exit_code == 2


# --- the in-memory API (the language server's) ------------------------------------

def test_lint_source_reads_unsaved_text(tmp_path):
    path = tmp_path / "d.al"
    path.write_text(SWITCH, encoding="utf-8")  # what is on disk is clean
    edited = dedent(SWITCH).replace("  switch.\n", "  switch.\n  ghost.\n")
    found = lint_source(edited, str(path))
    assert located(found) == [("W101", "d.al", 3, 3)]


def test_lint_source_of_a_scenario_with_its_domain_in_memory(tmp_path):
    domain = dedent(SWITCH).replace("flip(S) causes -on(S) if on(S).", "")
    scenario = "initially\n  on(s1).\ngoal\n  -on(s1).\n"
    path = str(tmp_path / "scene.al")
    found = lint_source(scenario, path, domain_text=domain, domain_path=str(tmp_path / "domain.al"))
    assert codes(found) and set(codes(found)) == {"W501"}
    assert all(d.span.path == path for d in found)
    assert lint_source(scenario, path, domain_text=domain, domain_path=str(tmp_path / "domain.al"),
                       semantic=False) == []


def test_lint_source_without_clingo(tmp_path):
    _, example, _ = documented()["W301"]
    path = str(tmp_path / "d.al")
    assert codes(lint_source(example[0][1], path)) == ["W301"]
    assert lint_source(example[0][1], path, semantic=False) == []


def test_the_probe_asks_per_fluent_and_action_predicate(tmp_path):
    # The probe's questions, like the compiled program, never name a fluent or
    # action inside holds/2, action/2 or the reference state: a rule per action
    # or fluent of that shape scans every ground one (quadratic at scale).
    from alc.check import check
    from alc.lint.project import parse_text
    from alc.lint.shape import conflicts
    from alc.lint.states import _differs, _initial_state, _program, _questions

    generated = tmp_path / "generated.al"
    generated.write_text(generated_domain(100), encoding="utf-8")
    for path in sorted({domain for domain, _ in SHIPPED} | {generated}):
        source = parse_text(path.read_text(encoding="utf-8"), str(path))
        model = check(source.document, None, Diagnostics())
        text = _program(model, _initial_state(model), _questions(model, list(enumerate(conflicts(model)))))
        text += "#program alc_lint_ref.\n" + _differs(model)
        assert literals_naming_a_fluent(text, predicates={**INTERFACE, "alc_lint_ref": 1}) == [], path.name


# --- the probe in parts -------------------------------------------------------

def _lint_with_parts(paths, monkeypatch, size, forked):
    from alc.lint import states
    monkeypatch.setattr(states, "PART_SIZE", size)
    if not forked:
        monkeypatch.setattr(states, "workers", lambda tasks: 1)
    found = lint_paths(paths)
    monkeypatch.undo()
    # Which of equally few laws W302 names is clingo's choice: compare how many.
    return sorted(("W302",) if d.code == "W302" else
                  (d.code, d.message, str(d.span.path), d.span.line, d.span.column) if d.span else
                  (d.code, d.message) for d in found)


def test_the_probe_in_parts_finds_what_the_probe_of_the_whole_finds(tmp_path, monkeypatch):
    # Every documented example and fix, the shipped domains, and a generated
    # domain of many modules with a module whose constraints no state satisfies:
    # each component its own part (probed in forked workers where there are
    # several cores, and in this process), against the whole in one probe.
    folders = []
    for code, (_, example, fixed) in documented().items():
        for kind, blocks in (("example", example), ("fixed", fixed)):
            folder = tmp_path / f"{code}-{kind}"
            write_blocks(folder, blocks)
            folders.append(folder)
    generated = tmp_path / "generated"
    generated.mkdir()
    write(generated, "generated.al", generated_domain(300))
    broken = tmp_path / "broken"
    broken.mkdir()
    write(broken, "broken.al", generated_domain(300).replace(
        "\nlaws\n", "\nlaws\n  false if m1_ok(I).\n  false if -m1_ok(I).\n", 1))
    # A loop of negated fluents in one component keeps the textbook lowering for
    # the whole domain; a part without the loop must be lowered so too (the two
    # differ on an initial state where a CR rule leaves `h` unknown: W301, W303).
    looped = tmp_path / "looped"
    looped.mkdir()
    write(looped, "looped.al", """
        sorts
          s.
        objects
          o : s.
        fluents
          basic f.
          basic g.
          basic h.
          defined k.
        actions
          agent a.
          agent b.
        laws
          -f if -g.
          -g if -f.
          b causes f.
          k if -h.
          impossible a if -k.
          r: initially h :+ .
    """)
    assert {"W301", "W303"} <= set(codes(lint_paths([looped])))
    for paths in [[f] for f in folders] + [[DOMAINS], [generated], [broken], [looped]]:
        whole = _lint_with_parts(paths, monkeypatch, 10 ** 9, forked=False)
        assert _lint_with_parts(paths, monkeypatch, 1, forked=True) == whole, paths
        assert _lint_with_parts(paths, monkeypatch, 1, forked=False) == whole, paths


def _lint_codes(path) -> list[str]:
    return codes(lint_paths([path]))


def test_the_probe_in_parts_runs_in_a_daemonic_process(tmp_path, monkeypatch):
    # The language server lints in a worker of a process pool, which may not
    # fork workers of its own: the parts are then probed one after the other.
    import multiprocessing

    from alc.lint import states
    write(tmp_path, "generated.al", generated_domain(300))
    monkeypatch.setattr(states, "PART_SIZE", 1)
    with multiprocessing.get_context("fork").Pool(1) as pool:
        assert pool.apply(_lint_codes, (tmp_path,)) == _lint_codes(tmp_path)


def _die_in_a_worker(index, cut=None, deadline=None):
    import multiprocessing
    import os

    from alc.lint import states
    if multiprocessing.parent_process() is not None:
        os._exit(9)
    return states._probe_task.__wrapped__(index, cut, deadline)


def test_the_probe_in_parts_survives_a_worker_that_dies(tmp_path, monkeypatch):
    # A worker killed (for its memory, say) breaks the pool; the parts are then
    # probed in the linting process, with the same findings.
    from alc.lint import states
    write(tmp_path, "generated.al", generated_domain(300))
    monkeypatch.setattr(states, "PART_SIZE", 1)
    monkeypatch.setattr(states, "workers", lambda tasks: 2)
    expected = _lint_codes(tmp_path)
    _die_in_a_worker.__wrapped__ = states._probe_task
    monkeypatch.setattr(states, "_probe_task", _die_in_a_worker)
    assert _lint_codes(tmp_path) == expected
