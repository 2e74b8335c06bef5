"""The editor support under editors/: the TextMate grammar (tokenized by
vscode-textmate, as VS Code does, when node and npm are installed) and the VS
Code extension's manifest. Every keyword of grammar/al.lark must be covered by
the grammar, so that it cannot drift from the parser.
"""

from __future__ import annotations

import json
import re
import shutil
import subprocess

import pytest

from alc.diagnostics import Diagnostics
from alc.check import check
from alc.parse import KEYWORDS, parse

from helpers import ROOT

EDITORS = ROOT / "editors"
VSCODE = EDITORS / "vscode"
GRAMMAR = VSCODE / "syntaxes" / "al.tmLanguage.json"
SAMPLE = VSCODE / "test" / "sample"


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
