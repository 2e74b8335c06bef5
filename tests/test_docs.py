"""Every example of docs/language.md runs, and docs/manifest.schema.json fits the
manifests alc writes.

The fenced blocks of docs/language.md say what they are in their info string:

    ```al domain=NAME [extends=BASE]
        a domain file NAME.al (BASE's text, then this block's): compiles cleanly.
    ```al scenario=NAME of=DOMAIN [extends=BASE] [checks]
        a scenario of the domain block DOMAIN: compiles cleanly, then each check:
        plan=N | plan=none     alc plan finds a shortest plan of N steps (or none)
        plans=M                alc plan --all lists M distinct shortest plans
        concurrent             plan with --concurrent
        max-steps=K            plan with --max-steps K (default alc plan's, PLAN_STEPS)
        explain=N              alc explain finds N explanations
        explain=consistent     alc explain finds nothing to explain
        all                    explain with --all
        defaults-off=D1,D2     the defaults that do not hold in every explanation
        cr=subset              --cr-semantics subset (for plan and explain)
        query=LIT[@STEP]:ANS   alc query LIT [--at STEP] answers ANS (repeatable)
    ```al error=CODE [of=DOMAIN] [extends=BASE]
        compiling (as a domain, or as a scenario of DOMAIN) reports CODE and only CODE.
    ```asp from=NAME
        every line that is not blank and not a comment is a line of the programs
        compiled from the block NAME.
    ```console
        `$ alc ...` lines and the output they print, run in order in one folder
        where `domains/` is the repository's; timings are not compared.
    ```python run
        run in that folder after the console blocks before it; a ```text output
        block right after it is what it prints.
"""

from __future__ import annotations

import contextlib
import io
import json
import re
import shlex
from dataclasses import dataclass, field
from pathlib import Path

import pytest
from lark import Lark, Token
from typer.testing import CliRunner

from alc.cli import PLAN_STEPS, app
from alc.diagnostics import CODES, CompileFailed, Diagnostics
from alc.parse import LARK_OPTIONS, grammar, parse_literal
from alc.pipeline import compile_files

from helpers import ROOT, SHIPPED

DOC = ROOT / "docs" / "language.md"
SCHEMA = ROOT / "docs" / "manifest.schema.json"
FENCE = re.compile(r"^```([A-Za-z]*)[ \t]*([^\n]*)\n(.*?)^```[ \t]*$", re.M | re.S)
TIMING = re.compile(r"\d+\.\d+s\b")
KINDS = ("domain", "scenario", "error")


@dataclass
class Block:
    lang: str
    info: dict
    text: str
    line: int
    flags: set = field(default_factory=set)
    queries: list = field(default_factory=list)

    @property
    def name(self) -> str | None:
        return self.info.get("domain") or self.info.get("scenario")

    def __str__(self) -> str:
        return f"docs/language.md:{self.line}: ```{self.lang} {' '.join(f'{k}={v}' for k, v in self.info.items())}"


def _blocks() -> list[Block]:
    text = DOC.read_text(encoding="utf-8")
    blocks = []
    for match in FENCE.finditer(text):
        lang, info, body = match.group(1), match.group(2).split(), match.group(3)
        line = text.count("\n", 0, match.start()) + 1
        block = Block(lang, {}, body, line)
        for word in info:
            key, sep, value = word.partition("=")
            if not sep:
                block.flags.add(key)
            elif key == "query":
                block.queries.append(value)
            else:
                assert key not in block.info, f"{block}: `{key}` given twice"
                block.info[key] = value
        blocks.append(block)
    return blocks


BLOCKS = _blocks()
AL = [b for b in BLOCKS if b.lang == "al"]
NAMED = {b.name: b for b in AL if b.name}


def _id(block: Block) -> str:
    kind = next((k for k in KINDS if k in block.info), "?")
    return f"line{block.line}-{kind}-{block.info.get(kind, '')}"


def _full_text(block: Block) -> str:
    """The file's text: the base block's (recursively), then this block's."""
    base = block.info.get("extends")
    if base is None:
        return block.text
    assert base in NAMED, f"{block}: no block named `{base}`"
    return _full_text(NAMED[base]) + "\n" + block.text


def _write(block: Block, folder: Path, name: str) -> Path:
    path = folder / f"{name}.al"
    path.write_text(_full_text(block), encoding="utf-8")
    return path


def _files(block: Block, folder: Path) -> tuple[Path, Path | None]:
    """(domain path, scenario path or None) for a domain, scenario or error block."""
    of = block.info.get("of")
    if "domain" in block.info:
        return _write(block, folder, block.info["domain"]), None
    if "error" in block.info and of is None:
        return _write(block, folder, f"error_{block.line}"), None
    assert of in NAMED and "domain" in NAMED[of].info, f"{block}: `of={of}` names no domain block"
    domain = _write(NAMED[of], folder, of)
    name = block.info.get("scenario") or f"error_{block.line}"
    return domain, _write(block, folder, name)


def _compile(block: Block, folder: Path):
    domain, scenario = _files(block, folder)
    return compile_files(domain, scenario)


def _codes(failure: CompileFailed) -> list[str]:
    return sorted({d.code for d in failure.diagnostics})


def _messages(failure: CompileFailed) -> str:
    return "\n".join(f"{d.code} {d.name}: {d.message}" for d in failure.diagnostics.sorted())


# --- the blocks are well-formed --------------------------------------------------

def test_every_al_block_says_what_it_is():
    assert AL, "docs/language.md has no ```al blocks"
    for block in AL:
        kinds = [k for k in KINDS if k in block.info]
        assert len(kinds) == 1, f"{block}: give exactly one of domain=, scenario=, error="
        if "scenario" in block.info:
            assert "of" in block.info, f"{block}: a scenario needs of=DOMAIN"
    names = [b.name for b in AL if b.name]
    assert len(names) == len(set(names)), "two blocks share a name"


def test_every_construct_of_the_grammar_is_shown():
    """Every rule and alternative of grammar/al.lark, the kinds of declaration and
    both kinds of comment occur in a block that compiles cleanly."""
    tree_parser = Lark(grammar(), **LARK_OPTIONS)  # alc's parser builds no tree to look at
    wanted = set()
    for rule in tree_parser.rules:
        origin = rule.origin.name
        origin = getattr(origin, "value", origin)
        name = rule.alias or (None if rule.options.expand1 else origin)
        if name and not name.startswith("_"):
            wanted.add(name)
    # function_term is parsed only to be refused (C157): an error block shows it
    wanted -= {"function_term"}
    wanted |= {"BASIC", "DEFINED", "AGENT", "EXOGENOUS", "INITIALLY", "TRUE", "FALSE"}
    wanted |= {f"COMPARE {op}" for op in ("=", "!=", "<", "<=", ">", ">=")}
    seen = set()
    comments = set()
    for block in AL:
        if "error" in block.info:
            continue
        tree = tree_parser.parse(block.text, start="start")
        for node in tree.iter_subtrees():
            seen.add(node.data)
            for child in node.children:
                if isinstance(child, Token):
                    seen.add(child.type)
                    if child.type == "COMPARE":
                        seen.add(f"COMPARE {child.value}")
        if re.search(r"%\*.*?\*%", block.text, re.S):
            comments.add("block")
        if re.search(r"(?m)%(?!\*)[^\n]*$", re.sub(r"%\*.*?\*%", "", block.text, flags=re.S)):
            comments.add("line")
    assert not (wanted - seen), f"never shown in a clean block: {sorted(wanted - seen)}"
    assert comments == {"block", "line"}


# --- AL blocks -----------------------------------------------------------------

@pytest.mark.parametrize("block", [b for b in AL if "error" not in b.info], ids=_id)
def test_block_compiles(block, tmp_path):
    try:
        compiled = _compile(block, tmp_path)
    except CompileFailed as failure:
        pytest.fail(f"{block} does not compile:\n{_messages(failure)}")
    if "scenario" in block.info:
        assert compiled.scenario is not None
        _run_checks(block, compiled)
    else:
        assert not (block.flags or block.queries or set(block.info) - {"domain", "extends"}), \
            f"{block}: checks belong on scenario blocks"


@pytest.mark.parametrize("block", [b for b in AL if "error" in b.info], ids=_id)
def test_error_block(block, tmp_path):
    code = block.info["error"]
    assert code in CODES, f"{block}: {code} is not a registered code"
    with pytest.raises(CompileFailed) as caught:
        _compile(block, tmp_path)
    assert _codes(caught.value) == [code], f"{block}:\n{_messages(caught.value)}"


def _mode(block: Block) -> tuple[bool, str]:
    return "concurrent" in block.flags, block.info.get("cr", "cardinality")


def _plan(compiled, block: Block, all_plans: bool):
    """As `alc plan` does: the history as it is, else explained minimally."""
    from alc.explain import plan_scenario

    concurrent, semantics = _mode(block)
    max_steps = int(block.info.get("max-steps", PLAN_STEPS))
    return plan_scenario(compiled, max_steps, all_plans, not concurrent, semantics)


def _run_checks(block: Block, compiled) -> None:
    from alc.check import check_query
    from alc.explain import explain, query

    info = block.info
    if "plan" in info:
        result = _plan(compiled, block, all_plans=False)
        if info["plan"] == "none":
            assert result.status == "no-plan", f"{block}: {result.to_json()}"
        else:
            assert result.status == "found", f"{block}: {result.status}"
            assert result.length == int(info["plan"]), f"{block}: a plan of {result.length} steps"
    if "plans" in info:
        result = _plan(compiled, block, all_plans=True)
        assert result.status == "found", f"{block}: {result.status}"
        assert len(result.plans) == int(info["plans"]), f"{block}: {len(result.plans)} plans"
    if "explain" in info:
        _, semantics = _mode(block)
        result = explain(compiled, "all" in block.flags, semantics)
        if info["explain"] == "consistent":
            assert result.status == "consistent", f"{block}: {result.to_json()}"
        else:
            assert result.status == "explained", f"{block}: {result.status}"
            assert len(result.explanations) == int(info["explain"]), \
                f"{block}: {[e.to_json() for e in result.explanations]}"
    if "defaults-off" in info:
        _, semantics = _mode(block)
        result = explain(compiled, "all" in block.flags, semantics)
        common = None
        for explanation in result.explanations:
            names = {name for name, _ in explanation.defaults}
            common = names if common is None else common & names
        assert sorted(common or ()) == sorted(info["defaults-off"].split(",")), f"{block}: {common}"
    for wanted in block.queries:
        text, _, answer = wanted.rpartition(":")
        literal_text, _, step = text.partition("@")
        diagnostics = Diagnostics()
        literal = parse_literal(literal_text, "<query>", diagnostics)
        assert literal is not None and check_query(compiled.model, literal, diagnostics), \
            f"{block}: query {literal_text}: {[d.message for d in diagnostics]}"
        _, semantics = _mode(block)
        result = query(compiled, literal, int(step) if step else None, semantics)
        assert result is not None, f"{block}: the history is unexplainable"
        assert result.answer == answer, f"{block}: {literal_text} is {result.answer}"


# --- ASP blocks ----------------------------------------------------------------

ASP = [b for b in BLOCKS if b.lang == "asp"]


@pytest.mark.parametrize("block", ASP, ids=lambda b: f"line{b.line}-from-{b.info.get('from')}")
def test_asp_block_is_compiled_output(block, tmp_path):
    source = block.info.get("from")
    assert source in NAMED, f"{block}: from= names no ```al block"
    compiled = _compile(NAMED[source], tmp_path)
    lines = set()
    for text in compiled.programs():
        lines.update(line.strip() for line in text.splitlines())
    shown = [line.strip() for line in block.text.splitlines()]
    missing = [line for line in shown if line and not line.startswith("%") and line not in lines]
    assert not missing, f"{block}: not in the compiled program: {missing}"


# --- console and Python blocks -------------------------------------------------

def _normalise(text: str) -> str:
    return "\n".join(TIMING.sub("N.NNNs", line).rstrip() for line in text.strip("\n").splitlines())


def test_console_and_python_blocks(tmp_path, monkeypatch):
    (tmp_path / "domains").symlink_to(ROOT / "domains", target_is_directory=True)
    monkeypatch.chdir(tmp_path)
    ran = 0
    for index, block in enumerate(BLOCKS):
        if block.lang == "console":
            for command, expected in _commands(block):
                words = shlex.split(command)
                assert words[0] == "alc", f"{block}: only alc commands run here"
                result = CliRunner().invoke(app, words[1:])
                assert "Traceback" not in result.output
                assert _normalise(result.output) == _normalise(expected), \
                    f"{block}: `{command}` printed:\n{result.output}"
                ran += 1
        elif block.lang == "python" and "run" in block.flags:
            out = io.StringIO()
            with contextlib.redirect_stdout(out):
                exec(compile(block.text, str(block), "exec"), {"__name__": "__doc_example__"})
            following = BLOCKS[index + 1] if index + 1 < len(BLOCKS) else None
            if following is not None and following.lang == "text" and "output" in following.flags:
                assert _normalise(out.getvalue()) == _normalise(following.text), \
                    f"{block} printed:\n{out.getvalue()}"
            ran += 1
    assert ran, "docs/language.md runs no command"


def _commands(block: Block) -> list[tuple[str, str]]:
    commands: list[tuple[str, list[str]]] = []
    for line in block.text.splitlines():
        if line.startswith("$ "):
            commands.append((line[2:], []))
        else:
            assert commands, f"{block}: output before the first `$ ` command"
            commands[-1][1].append(line)
    return [(command, "\n".join(output)) for command, output in commands]


# --- the diagnostics table -----------------------------------------------------

def test_diagnostics_table_lists_the_registry():
    text = DOC.read_text(encoding="utf-8")
    section = text.split("\n## Diagnostics", 1)
    assert len(section) == 2, "docs/language.md has no `## Diagnostics` section"
    body = section[1].split("\n## ", 1)[0]
    rows = re.findall(r"^\| ([A-Z]\d{3}) \| `([a-z0-9-]+)` \|", body, re.M)
    listed = sorted(rows)
    registry = sorted((rule.code, rule.name) for rule in CODES.values() if rule.code[0] in "CSHPO")
    assert len(set(listed)) == len(listed), "a code is listed twice"
    assert listed == registry


# --- the manifest schema -------------------------------------------------------

def _manifests(tmp_path: Path):
    for domain, scenario in SHIPPED:
        yield f"{domain.name}+{scenario.name if scenario else '-'}", compile_files(domain, scenario)
    for block in AL:
        if "error" not in block.info:
            folder = tmp_path / f"block{block.line}"
            folder.mkdir()
            yield str(block), _compile(block, folder)


def test_manifest_schema_validates_every_manifest(tmp_path):
    jsonschema = pytest.importorskip("jsonschema")
    schema = json.loads(SCHEMA.read_text(encoding="utf-8"))
    jsonschema.Draft202012Validator.check_schema(schema)
    validator = jsonschema.Draft202012Validator(schema)
    count = 0
    for name, compiled in _manifests(tmp_path):
        manifest = json.loads(json.dumps(compiled.manifest(), sort_keys=True))
        errors = sorted(validator.iter_errors(manifest), key=lambda e: list(e.absolute_path))
        assert not errors, f"{name}: " + "; ".join(
            f"{'/'.join(map(str, e.absolute_path))}: {e.message}" for e in errors[:5])
        count += 1
    assert count >= len(SHIPPED)


def test_manifest_schema_rejects_what_is_not_a_manifest():
    jsonschema = pytest.importorskip("jsonschema")
    schema = json.loads(SCHEMA.read_text(encoding="utf-8"))
    validator = jsonschema.Draft202012Validator(schema)
    manifest = json.loads(json.dumps(compile_files(*SHIPPED[1]).manifest()))
    assert validator.is_valid(manifest)
    for broken in ({**manifest, "format": "something-else"},
                   {k: v for k, v in manifest.items() if k != "signature"},
                   {**manifest, "scenario": {"current_step": -1}}):
        assert not validator.is_valid(broken)


def test_manifest_with_a_calibration_is_valid(tmp_path):
    """A calibration file beside the domain adds its source and overrides."""
    jsonschema = pytest.importorskip("jsonschema")
    schema = json.loads(SCHEMA.read_text(encoding="utf-8"))
    domain = _write(NAMED["office"], tmp_path, "office")
    (tmp_path / "office.calibration.json").write_text(json.dumps({
        "commit_threshold": 0.9, "defaults": {"p_success": 0.7},
        "fluents": {"at": {"p_observed_if_true": 0.95, "prior_confidence": 0.9}},
        "actions": {"go": {"p_success": 0.75}}}), encoding="utf-8")
    manifest = json.loads(json.dumps(compile_files(domain).manifest()))
    assert manifest["calibration"]["source"]["path"] == "office.calibration.json"
    jsonschema.Draft202012Validator(schema).validate(manifest)


def test_manifest_written_by_alc_compile_is_valid(tmp_path):
    """The file `alc compile` writes, not only the dictionary."""
    jsonschema = pytest.importorskip("jsonschema")
    schema = json.loads(SCHEMA.read_text(encoding="utf-8"))
    domain, scenario = SHIPPED[1]
    result = CliRunner().invoke(app, ["compile", str(domain), str(scenario), "-o", str(tmp_path)])
    assert result.exit_code == 0, result.output
    manifest = json.loads((tmp_path / f"{domain.stem}.json").read_text(encoding="utf-8"))
    jsonschema.Draft202012Validator(schema).validate(manifest)
