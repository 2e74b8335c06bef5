"""Attacks through alc's inputs (issue 14): each test plants or feeds what an
attacker could, and checks that alc neither runs it nor is misled by it."""

from __future__ import annotations

import hashlib
import json
import os
import pickle
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
RESTAURANT = ROOT / "domains" / "restaurant" / "restaurant.al"


def _alc(*args, env=None, cwd=None):
    return subprocess.run([sys.executable, "-m", "alc", *map(str, args)], capture_output=True,
                          text=True, env={**os.environ, **(env or {})}, cwd=cwd or ROOT)


# --- 1. the parser's cache runs no code -------------------------------------

class _Payload:
    def __init__(self, marker: Path):
        self.marker = marker

    def __reduce__(self):
        return exec, (f"open({str(self.marker)!r}, 'w').close()",)


def test_a_planted_pickle_in_the_cache_folder_is_never_loaded(tmp_path):
    marker = tmp_path / "ran"
    folder = tmp_path / "cache" / "alc"
    folder.mkdir(parents=True)
    planted = b"not the hash\n" + pickle.dumps(_Payload(marker))
    for name in ("parser.lark", "parser.json"):
        (folder / name).write_bytes(planted)
    done = _alc("schema", RESTAURANT, env={"XDG_CACHE_HOME": str(tmp_path / "cache")})
    assert done.returncode == 0, done.stderr
    assert not marker.exists()
    assert (folder / "parser.lark").read_bytes() == planted   # not even opened and rewritten


def test_tables_that_another_user_could_have_written_are_rebuilt(tmp_path, monkeypatch):
    from alc import parse as module
    from alc.diagnostics import Diagnostics

    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    text = "sorts\n  room :: location.\n"
    try:
        module.parser.cache_clear()
        module.parse(text, "a.al", Diagnostics())
        kept = tmp_path / "alc" / "parser.json"
        assert kept.stat().st_mode & 0o077 == 0
        # Tables that would read `Room` as a name: trusted, they would parse this.
        forged = kept.read_text(encoding="utf-8").replace("[a-z][A-Za-z0-9_]*", "[A-Za-z][A-Za-z0-9_]*")
        assert forged != kept.read_text(encoding="utf-8")
        kept.write_text(forged, encoding="utf-8")
        kept.chmod(0o666)
        module.parser.cache_clear()
        diagnostics = Diagnostics()
        module.parse("sorts\n  Room :: location.\n", "a.al", diagnostics)
        assert [d.code for d in diagnostics] == ["S101"]
        assert kept.read_text(encoding="utf-8") != forged and kept.stat().st_mode & 0o077 == 0
    finally:
        module.parser.cache_clear()


# --- 3. a NUL cuts no program short --------------------------------------------

def _cli(*args):
    from typer.testing import CliRunner

    from alc.cli import app

    result = CliRunner().invoke(app, [str(a) for a in args])
    assert "Traceback" not in result.output
    return result


def _scenario_with(tmp_path: Path, old: str, new: str, name: str = "scene.al") -> tuple[Path, Path]:
    """restaurant.al and a copy of one of its scenarios with ``old`` replaced."""
    domain = tmp_path / "restaurant.al"
    domain.write_text(RESTAURANT.read_text(encoding="utf-8"), encoding="utf-8")
    source = (RESTAURANT.parent / "return_dish.al").read_text(encoding="utf-8")
    assert old in source
    scenario = tmp_path / name
    scenario.write_text(source.replace(old, new), encoding="utf-8", newline="")
    return domain, scenario


GOAL = "goal\n  has_location(ds1, a3), -in_hand(rob1, ds1)."
NUL_GOAL = "goal\n  has_location(ds1, a3), % \x00\n  -in_hand(rob1, ds1)."


def _located(stdout: str) -> list[tuple]:
    return [(d["code"], d["location"]["row"], d["location"]["column"]) for d in json.loads(stdout)]


@pytest.mark.parametrize("command", ["plan", "explain"])
def test_a_nul_in_a_comment_is_reported_where_it_stands(tmp_path, command):
    # The comment is inside the goal's statement, whose quote the program carries.
    domain, scenario = _scenario_with(tmp_path, GOAL, NUL_GOAL)
    result = _cli(command, domain, scenario, "--format", "json")
    assert result.exit_code == 1
    assert _located(result.stdout) == [("S108", 17, 28)]


def test_lint_reports_a_nul_and_does_not_say_all_clean(tmp_path):
    _scenario_with(tmp_path, GOAL, NUL_GOAL)
    result = _cli("lint", tmp_path, "--format", "json")
    assert result.exit_code == 1
    assert ("S108", 17, 28) in _located(result.stdout)


def test_the_language_server_reports_a_nul_in_an_open_file():
    from alc.lsp.source import Source

    source = Source("a.al")
    source.update("sorts\n  room.\n\nfluents\n  basic f. % \x00\n")
    assert [(d.code, d.span.line, d.span.column) for d in source.check()] == [("S108", 5, 14)]


def test_a_lone_surrogate_from_an_editor_is_reported(tmp_path):
    from alc.diagnostics import Diagnostics
    from alc.parse import parse

    diagnostics = Diagnostics()
    parse("sorts\n  room. % \udcff\n", "a.al", diagnostics)
    assert [(d.code, d.span.line, d.span.column) for d in diagnostics] == [("S108", 2, 11)]


# --- 13. lines end where the parser and the editor end them ------------------------

TYPO = ("has_location(t2, a4).", "has_locaton(t2, a4).")


def _quoted(stderr: str) -> tuple[str, str]:
    """The location and the quoted source line of the first rendered diagnostic."""
    lines = stderr.splitlines()
    return lines[0].split(": ")[0], lines[2].split(" | ", 1)[1]


@pytest.mark.parametrize("separator", ["\x0c", "\u2028", "\x85", "\x0b", "\x1c"])
def test_a_comment_with_a_line_separator_of_pythons_quotes_the_right_line(tmp_path, separator):
    old = "% as the robot knows"
    domain, scenario = _scenario_with(tmp_path, old, f"% as the{separator} robot knows")
    text = scenario.read_text(encoding="utf-8").replace(*TYPO)
    scenario.write_text(text, encoding="utf-8")
    result = _cli("plan", domain, scenario)
    assert result.exit_code == 1
    assert _quoted(result.stderr) == (f"{scenario}:12:3", "  has_locaton(t2, a4).")


def test_a_file_with_lone_cr_line_ends_has_its_lines(tmp_path):
    domain, scenario = _scenario_with(tmp_path, *TYPO)
    scenario.write_bytes(scenario.read_bytes().replace(b"\n", b"\r"))
    result = _cli("plan", domain, scenario)
    assert result.exit_code == 1
    assert _quoted(result.stderr) == (f"{scenario}:12:3", "  has_locaton(t2, a4).")
    scenario.write_bytes(scenario.read_bytes().replace(b"\r", b"\r\n"))
    assert _quoted(_cli("plan", domain, scenario).stderr) == (f"{scenario}:12:3", "  has_locaton(t2, a4).")
    # A lone \r in a comment ends the comment, as an editor shows it.
    domain, scenario = _scenario_with(tmp_path, "  -locked(d2).\n", "  -locked(d2). % x\r  has_locaton(t2, a4).\n")
    result = _cli("plan", domain, scenario)
    assert result.exit_code == 1
    assert _quoted(result.stderr) == (f"{scenario}:11:3", "  has_locaton(t2, a4).")


def test_a_byte_order_mark_is_skipped_and_columns_stay(tmp_path):
    domain, scenario = _scenario_with(tmp_path, GOAL, GOAL)
    scenario.write_bytes(b"\xef\xbb\xbf" + scenario.read_bytes())
    assert _cli("plan", domain, scenario).exit_code == 0
    scenario.write_bytes(b"\xef\xbb\xbfinitially :- x.\n")
    result = _cli("plan", domain, scenario, "--format", "json")
    assert result.exit_code == 1 and _located(result.stdout)[0] == ("S103", 1, 11)


def test_the_language_server_counts_lines_as_the_protocol_does():
    from alc.lsp.source import Source

    source = Source("a.al")
    source.update("sorts\r  room.\r  Room.\r")
    assert [(d.code, d.span.line, d.span.column) for d in source.check()] == [("S101", 3, 3)]
    assert source.line_text(3) == "  Room."
    source.update("\ufeffsorts\n  Room.\n")   # an editor that sends the mark counts it
    assert [(d.code, d.span.line, d.span.column) for d in source.check()] == [("S101", 2, 3)]
    source.update("\ufeffsorts Room.\n")
    assert [(d.code, d.span.line, d.span.column) for d in source.check()] == [("S101", 1, 8)]


# --- 2. a file's name is no part of the program ------------------------------------

INJECTED = "r\n#program step(t).\ngoal(t).\n%.al"
SCRIPT = "s\n#script (python)\nimport os\nos.system('touch ran')\n#end.\n%.al"


def _named(tmp_path: Path, name: str) -> Path:
    path = tmp_path / name
    path.write_text(RESTAURANT.read_text(encoding="utf-8"), encoding="utf-8")
    return path


def test_a_domain_named_to_end_the_comment_plans_as_any_other(tmp_path):
    domain = _named(tmp_path, INJECTED)
    result = _cli("plan", domain, RESTAURANT.parent / "return_dish.al", "--format", "json")
    assert result.exit_code == 0
    assert len(json.loads(result.stdout)["plans"][0]) == 5


def test_lint_of_a_domain_named_to_end_the_comment_warns_as_of_any_other(tmp_path):
    # The name adds a constraint that no state meets: lint warned of unreachable laws.
    for folder, name in (("plain", "restaurant.al"), ("odd", "r\n#program step(t).\n:- step(t).\n%.al")):
        (tmp_path / folder).mkdir()
        _named(tmp_path / folder, name)
        (tmp_path / folder / "return_dish.al").write_text(
            (RESTAURANT.parent / "return_dish.al").read_text(encoding="utf-8"), encoding="utf-8")
    plain = _cli("lint", tmp_path / "plain", "--format", "json")
    odd = _cli("lint", tmp_path / "odd", "--format", "json")
    assert odd.exit_code == plain.exit_code
    assert _located(odd.stdout) == _located(plain.stdout)


@pytest.mark.parametrize("name", [INJECTED, SCRIPT, "n\r\u2028\x85\u202e.al"])
def test_the_program_holds_only_what_alc_writes_whatever_the_names(tmp_path, name):
    import clingo.ast

    from alc.pipeline import compile_files

    domain = _named(tmp_path, name)
    scenario = tmp_path / f"{name}-scene.al"
    scenario.write_text((RESTAURANT.parent / "return_dish.al").read_text(encoding="utf-8"), encoding="utf-8")
    compiled = compile_files(domain, scenario)
    plain = compile_files(RESTAURANT, RESTAURANT.parent / "return_dish.al")
    for program, expected in zip(compiled.programs(), plain.programs()):
        kinds = []
        clingo.ast.parse_string(program, lambda s: kinds.append(s.ast_type))
        expected_kinds = []
        clingo.ast.parse_string(expected, lambda s: expected_kinds.append(s.ast_type))
        assert kinds == expected_kinds
        assert len(program.split("\n")) == len(expected.split("\n"))
        assert all(char == "\n" or char.isprintable() for char in program)
    assert [e["lines"] for e in compiled.domain.source_map] == [e["lines"] for e in plain.domain.source_map]


def test_a_comment_inside_a_statement_stays_out_of_the_program(tmp_path):
    domain, scenario = _scenario_with(tmp_path, GOAL, "goal\n  has_location(ds1, a3), % #script\n  -in_hand(rob1, ds1).")
    from alc.pipeline import compile_files

    program = compile_files(domain, scenario).scenario.text
    assert "#script" not in program
    assert "% scene.al:17:3: has_location(ds1, a3), -in_hand(rob1, ds1).\n" in program


# --- 4. alc hands clingo only what it writes -----------------------------------------

SCRIPT_BLOCK = "#script (python)\nimport os\nos.system('touch ran')\n#end.\n"


@pytest.mark.parametrize("extra, line", [
    ("a.\n" + SCRIPT_BLOCK, 2),
    ('a.\n#include "inc.lp".\n', 2),
    ("#const n = 3.\n", 1),
    ("a.\n% fine\nb. \x00 c.\n", 3),
])
def test_a_session_refuses_a_statement_alc_never_writes(tmp_path, monkeypatch, extra, line):
    from alc.guard import Refused
    from alc.pipeline import compile_files
    from alc.solve import Session

    monkeypatch.chdir(tmp_path)
    (tmp_path / "inc.lp").write_text("b.\n")
    programs = compile_files(RESTAURANT, RESTAURANT.parent / "return_dish.al").programs()
    with pytest.raises(Refused) as refused:
        Session(programs[:1] + [programs[1] + extra])
    assert refused.value.line == programs[1].count("\n") + line
    assert not (tmp_path / "ran").exists()


def test_what_only_looks_like_a_directive_passes():
    from alc.solve import Session

    text = '% #script (python) and #include "x" in a comment\n#program base.\na("#include").\n#show a/1.\n'
    assert [str(s) for m in Session([text]).models(shown=True) for s in m] == ['a("#include")']


def test_the_cli_reports_a_refused_program_as_p104_with_exit_2(monkeypatch):
    from alc.pipeline import Compiled

    programs = Compiled.programs
    monkeypatch.setattr(Compiled, "programs", lambda self: programs(self) + [SCRIPT_BLOCK])
    result = _cli("plan", RESTAURANT, RESTAURANT.parent / "return_dish.al", "--format", "json")
    assert result.exit_code == 2
    assert [d["code"] for d in json.loads(result.stdout)] == ["P104"]


@pytest.fixture
def artifact(tmp_path):
    done = _alc("compile", RESTAURANT, RESTAURANT.parent / "return_dish.al", "-o", tmp_path)
    assert done.returncode == 0, done.stderr
    return tmp_path / "restaurant.json"


def test_the_runtime_refuses_a_tampered_program_and_a_scripted_action(artifact):
    from alc import runtime
    from alc.guard import Refused

    manifest = runtime.load(artifact)
    assert runtime.from_history(manifest, [("move(rob1,a2)", 0)], horizon=1)
    with pytest.raises(Refused):
        runtime.from_history(manifest, [(f"move(rob1,a2), 0).\n{SCRIPT_BLOCK}hpd(move(rob1,a2)", 0)],
                             horizon=1)
    # Program and manifest both altered, so that the manifest's hash of the program fits.
    program = artifact.with_suffix(".lp")
    text = program.read_text(encoding="utf-8") + SCRIPT_BLOCK
    program.write_text(text, encoding="utf-8")
    data = json.loads(artifact.read_text(encoding="utf-8"))
    data["program"]["sha256"] = hashlib.sha256(text.encode("utf-8")).hexdigest()
    artifact.write_text(json.dumps(data), encoding="utf-8")
    with pytest.raises(Refused):
        runtime.from_history(runtime.load(artifact), [("move(rob1,a2)", 0)], horizon=1)
    from alc.runtime.goal import goal_holds

    with pytest.raises(Refused):
        goal_holds(runtime.load(artifact), [])


def test_the_runtime_does_not_parse_a_scenario_program_that_includes_a_file(artifact, tmp_path):
    from alc import runtime
    from alc.guard import Refused
    from alc.runtime.world import scenario_observations

    included = tmp_path / "included.lp"
    included.write_text("alc_now(7).\n")
    program = artifact.with_name("return_dish.lp")
    text = program.read_text(encoding="utf-8") + f'#include "{included}".\n'
    program.write_text(text, encoding="utf-8")
    data = json.loads(artifact.read_text(encoding="utf-8"))   # so that its hash of the program fits
    data["scenario"]["program"]["sha256"] = hashlib.sha256(text.encode("utf-8")).hexdigest()
    artifact.write_text(json.dumps(data), encoding="utf-8")
    with pytest.raises(Refused):
        scenario_observations(runtime.load(artifact))


def test_the_guard_imports_no_compiler():
    done = subprocess.run([sys.executable, "-c", "import sys, alc.guard, alc.runtime\n"
                           "print(sorted(m for m in sys.modules if m.split('.')[0] in ('lark', 'jinja2')"
                           " or m in ('alc.parse', 'alc.check', 'alc.lower', 'alc.emit')))"],
                          capture_output=True, text=True, cwd=ROOT)
    assert done.stdout.strip() == "[]", done.stderr


def test_docs_security_names_tests_that_exist():
    import re

    text = (ROOT / "docs" / "security.md").read_text(encoding="utf-8")
    named = set(re.findall(r"(test_\w+)\.py::(test_\w+)", text))
    defined = {(path.stem, name) for path in (ROOT / "tests").glob("test_*.py")
               for name in re.findall(r"(?m)^def (test_\w+)", path.read_text(encoding="utf-8"))}
    assert named and named <= defined, sorted(named - defined)
