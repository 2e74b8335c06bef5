"""The editor support under editors/: the TextMate grammar (tokenized by
vscode-textmate, as VS Code does, when node and npm are installed), the VS Code
extension's manifest, and the Vim syntax (run in Vim or Neovim when one is
installed). Every keyword of grammar/al.lark must be covered by both grammars,
so that they cannot drift from the parser.
"""

from __future__ import annotations

import json
import re
import shutil
import subprocess
from pathlib import Path

import pytest

from alc.diagnostics import Diagnostics
from alc.check import check
from alc.parse import KEYWORDS, parse

from helpers import ROOT

EDITORS = ROOT / "editors"
VSCODE = EDITORS / "vscode"
GRAMMAR = VSCODE / "syntaxes" / "al.tmLanguage.json"
SAMPLE = VSCODE / "test" / "sample"
VIM = EDITORS / "vim"


def lark_keywords() -> set[str]:
    """The words grammar/al.lark quotes: AL's keywords."""
    text = re.sub(r"^\s*//.*$", "", (ROOT / "grammar" / "al.lark").read_text(encoding="utf-8"), flags=re.M)
    return set(re.findall(r'"([a-z]+)"', text))


def test_lark_keywords_are_the_parsers():
    assert lark_keywords() == set(KEYWORDS)


def test_samples_are_real_al():
    diagnostics = Diagnostics()
    domain = parse((SAMPLE / "domain.al").read_text(encoding="utf-8"), "domain.al", diagnostics)
    scenario = parse((SAMPLE / "scene.al").read_text(encoding="utf-8"), "scene.al", diagnostics)
    check(domain, scenario, diagnostics)
    assert diagnostics.items == []


# --- the TextMate grammar and the VS Code extension ----------------------------

def test_textmate_grammar_names_every_keyword():
    """Each keyword is matched whole by a pattern of the grammar that is not the
    one for any name (Python's re reads these simple patterns as Oniguruma does);
    the tokenizer below checks the scopes they give."""
    grammar = json.loads(GRAMMAR.read_text(encoding="utf-8"))
    patterns = []

    def collect(node):
        if isinstance(node, dict):
            for key, value in node.items():
                if key in ("match", "begin") and isinstance(value, str) and "[a-z]" not in value:
                    patterns.append(re.compile(value))
                collect(value)
        elif isinstance(node, list):
            for value in node:
                collect(value)

    collect(grammar)
    for word in sorted(lark_keywords()):
        assert any(p.fullmatch(word) for p in patterns), f"no pattern of the grammar names `{word}`"


def test_extension_manifest_points_at_its_files():
    manifest = json.loads((VSCODE / "package.json").read_text(encoding="utf-8"))
    contributes = manifest["contributes"]
    assert [lang["id"] for lang in contributes["languages"]] == ["al-action"]
    language = contributes["languages"][0]
    assert language["extensions"] == [".al"]
    configuration = json.loads((VSCODE / language["configuration"]).read_text(encoding="utf-8"))
    assert configuration["comments"] == {"lineComment": "%", "blockComment": ["%*", "*%"]}
    [grammar] = contributes["grammars"]
    assert (VSCODE / grammar["path"]).resolve() == GRAMMAR
    assert json.loads(GRAMMAR.read_text(encoding="utf-8"))["scopeName"] == grammar["scopeName"]
    assert (VSCODE / manifest["main"]).is_file()
    assert contributes["configuration"]["properties"]["alc.command"]["default"] == "alc"
    ignored = (ROOT / ".gitignore").read_text(encoding="utf-8").split()
    assert "node_modules/" in ignored and "*.vsix" in ignored


def _npm_ready() -> None:
    node, npm = shutil.which("node"), shutil.which("npm")
    if node is None or npm is None:
        pytest.skip("node and npm are not installed: the TextMate grammar is not tokenized "
                    "(install Node.js 18 or later to run this test)")
    if not (VSCODE / "node_modules" / "vscode-textmate").is_dir():
        done = subprocess.run([npm, "ci", "--no-audit", "--no-fund"], cwd=VSCODE,
                              capture_output=True, text=True, timeout=300)
        assert done.returncode == 0, f"npm ci in editors/vscode failed:\n{done.stderr}"


def test_textmate_grammar_tokenizes_the_shipped_domains():
    _npm_ready()
    done = subprocess.run(["node", "test/tokenize.js"], cwd=VSCODE, capture_output=True,
                          text=True, timeout=120)
    assert done.returncode == 0, f"editors/vscode/test/tokenize.js:\n{done.stderr}"
    summary = json.loads(done.stdout)
    shipped = sorted((ROOT / "domains").rglob("*.al")) + sorted(SAMPLE.glob("*.al"))
    assert summary["files"] == len(shipped)
    assert set(summary["keywords"]) == lark_keywords()
    assert summary["failures"] == 0


def test_extension_starts_and_restarts_the_server():
    """extension.js against stand-ins for VS Code and the language client, as
    VS Code itself does not run here."""
    if shutil.which("node") is None:
        pytest.skip("node is not installed: the extension's activation is not run")
    done = subprocess.run(["node", "test/activate.js"], cwd=VSCODE, capture_output=True,
                          text=True, timeout=60)
    assert done.returncode == 0, f"editors/vscode/test/activate.js:\n{done.stderr}"
    assert json.loads(done.stdout)["activated"]


# --- Vim and Neovim ------------------------------------------------------------

def vim_keywords() -> set[str]:
    found = set()
    for line in (VIM / "syntax" / "al.vim").read_text(encoding="utf-8").splitlines():
        words = line.split()
        if words[:2] == ["syn", "keyword"] and "contained" not in words:
            found.update(words[3:])
    return found


def test_vim_syntax_lists_every_keyword():
    assert vim_keywords() == lark_keywords()


# Written by the editor: for each line, `line:column:group` of each non-blank character.
PROBE = """\
let s:out = [&filetype . ' ' . get(b:, 'current_syntax', '')]
for s:l in range(1, line('$'))
  let s:text = getline(s:l)
  for s:c in range(1, len(s:text))
    if s:text[s:c - 1] !~ '\\s'
      call add(s:out, s:l . ':' . s:c . ':' . synIDattr(synID(s:l, s:c, 1), 'name'))
    endif
  endfor
endfor
call writefile(s:out, '{out}')
qa!
"""

# (file, a piece of a line, the token in it, the syntax group it must have)
VIM_EXPECTED = [
    ("domain.al", "sorts", "sorts", "alSection"),
    ("domain.al", "robot, box :: thing.", "::", "alOperator"),
    ("domain.al", "level = 0..3.", "0", "alNumber"),
    ("domain.al", "basic on(box, thing).", "basic", "alModifier"),
    ("domain.al", "basic on(box, thing).", "on", "alPredicate"),
    ("domain.al", "put(B, T) causes on(B, T) if -heavy(B).", "causes", "alKeyword"),
    ("domain.al", "put(B, T) causes on(B, T) if -heavy(B).", "B", "alVariable"),
    ("domain.al", "put(B, T) causes on(B, T) if -heavy(B).", "if", "alKeyword"),
    ("domain.al", "put(B, T) causes on(B, T) if -heavy(B).", "% a causal law", "alLineComment"),
    ("domain.al", "impossible put(B, T) if covered(B).", "impossible", "alKeyword"),
    ("domain.al", "-on(B, T2) if on(B, T1), T1 != T2.", "!=", "alOperator"),
    ("domain.al", "false if charge(R, L)", "false", "alBoolean"),
    ("domain.al", "guess: heavy(B) :+ box(B).", "guess", "alLabel"),
    ("domain.al", "guess: heavy(B) :+ box(B).", ":+", "alOperator"),
    ("domain.al", "|L - 3| / 2 > L \\ 2.", "|", "alOperator"),
    ("domain.al", "|L - 3| / 2 > L \\ 2.", "/", "alOperator"),
    ("domain.al", "|L - 3| / 2 > L \\ 2.", "\\", "alOperator"),
    ("domain.al", "start: initially on(B, T)", "initially", "alSection"),
    ("domain.al", "prefer light over start.", "over", "alKeyword"),
    ("domain.al", "T = rob1.", "rob1", "alName"),
    ("domain.al", "basic aimed : box.", "aimed", "alName"),      # a functional fluent, not a label
    ("domain.al", "T = rob1.", ".", "alPeriod"),
    ("domain.al", "%* Every construct", "Every", "alBlockComment"),
    ("domain.al", "grammars must give each", "grammars", "alBlockComment"),
    ("scene.al", "hpd(put(b1, rob1), 0).", "hpd", "alBuiltin"),
    ("scene.al", "obs(on(b1, rob1), true, 1).", "true", "alBoolean"),
]


def _run_vim(editor: str, path: Path, tmp_path: Path) -> tuple[str, dict[tuple[int, int], str]]:
    out = tmp_path / "groups.txt"
    probe = tmp_path / "probe.vim"
    probe.write_text(PROBE.format(out=out), encoding="utf-8")
    runtime = ["--cmd", f"set rtp^={VIM}", "-c", "filetype on", "-c", "syntax on",
               "-c", f"edit {path}", "-c", f"source {probe}"]
    if Path(editor).name == "nvim":
        command = [editor, "--headless", "-u", "NONE", "-i", "NONE"] + runtime
    else:
        command = [editor, "-N", "-u", "NONE", "-i", "NONE", "-es"] + runtime
    subprocess.run(command, cwd=tmp_path, capture_output=True, timeout=60, stdin=subprocess.DEVNULL)
    assert out.exists(), f"{editor} wrote nothing"
    first, *rows = out.read_text(encoding="utf-8").splitlines()
    groups = {}
    for row in rows:
        line, column, group = row.split(":", 2)
        groups[int(line), int(column)] = group
    return first, groups


@pytest.mark.parametrize("editor", ["vim", "nvim"])
def test_vim_syntax_highlights_the_sample(editor, tmp_path):
    found = shutil.which(editor)
    if found is None:
        pytest.skip(f"{editor} is not installed")
    results = {name: _run_vim(found, SAMPLE / name, tmp_path) for name in ("domain.al", "scene.al")}
    for name, (filetype, _) in results.items():
        assert filetype == "al al", f"{editor} took {name} for {filetype!r}"
    for name, piece, token, group in VIM_EXPECTED:
        lines = (SAMPLE / name).read_text(encoding="utf-8").splitlines()
        number = next(n for n, text in enumerate(lines, 1) if piece in text)
        column = lines[number - 1].index(token, lines[number - 1].index(piece)) + 1
        got = [results[name][1].get((number, column + i)) for i in range(len(token))
               if not token[i].isspace()]
        assert set(got) == {group}, f"{editor}: {name}:{number}:{column} `{token}` is {got}"
