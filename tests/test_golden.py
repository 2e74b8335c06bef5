"""Golden files per stage: each shipped domain and scenario as AST, ASP program and
manifest, and broken inputs as rendered diagnostics. Run pytest with
--update-golden to rewrite them, and review the diff."""

import dataclasses
import json
from pathlib import Path

import pytest

from alc import ast
from alc.diagnostics import CompileFailed, Diagnostics, render_all
from alc.emit import manifest_text
from alc.parse import parse
from alc.pipeline import compile_files

ROOT = Path(__file__).resolve().parent.parent
GOLDEN = Path(__file__).resolve().parent / "golden"
DOMAINS = ROOT / "domains"

CASES = [
    ("restaurant", "restaurant.al", None),
    ("restaurant", "restaurant.al", "return_dish.al"),
    ("restaurant", "restaurant.al", "locked_door.al"),
    ("restaurant", "restaurant.al", "scene_far.al"),
    ("blocks", "blocks.al", None),
    ("blocks", "blocks.al", "sussman.al"),
    ("textbook", "tweety.al", None),
    ("textbook", "circuit.al", "dark_bulb.al"),
]


def check_golden(request, path: Path, actual: str) -> None:
    if request.config.getoption("--update-golden"):
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(actual, encoding="utf-8")
        return
    assert path.exists(), f"no golden file {path}: run pytest --update-golden and review it"
    expected = path.read_text(encoding="utf-8")
    assert actual == expected, f"{path} differs: run pytest --update-golden and review the diff"


def dump(node, indent: int = 0) -> str:
    """A readable, stable rendering of an AST: node, span, fields; one per line."""
    pad = "  " * indent
    if isinstance(node, ast.Span):
        return f"{node.line}:{node.column}-{node.end_line}:{node.end_column}"
    if dataclasses.is_dataclass(node):
        fields = [f for f in dataclasses.fields(node) if f.name != "span"]
        simple = all(not dataclasses.is_dataclass(getattr(node, f.name))
                     and not isinstance(getattr(node, f.name), tuple) for f in fields)
        head = f"{type(node).__name__} @{dump(node.span)}"
        if simple:
            return pad + head + "".join(f" {f.name}={getattr(node, f.name)!r}" for f in fields)
        lines = [pad + head]
        for f in fields:
            value = getattr(node, f.name)
            if isinstance(value, tuple):
                lines.append(f"{pad}  {f.name}:" + ("" if value else " ()"))
                lines += [dump(v, indent + 2) for v in value]
            elif dataclasses.is_dataclass(value):
                lines.append(f"{pad}  {f.name}:")
                lines.append(dump(value, indent + 2))
            else:
                lines.append(f"{pad}  {f.name}={value!r}")
        return "\n".join(lines)
    return pad + repr(node)


def case_id(case) -> str:
    folder, domain, scenario = case
    return f"{Path(domain).stem}+{Path(scenario).stem}" if scenario else Path(domain).stem


@pytest.mark.parametrize("case", CASES, ids=case_id)
def test_ast(request, case):
    folder, domain, scenario = case
    name = scenario or domain
    text = (DOMAINS / folder / name).read_text(encoding="utf-8")
    diagnostics = Diagnostics()
    document = parse(text, name, diagnostics)
    assert not diagnostics.items
    actual = "\n".join(dump(item) for item in document.items) + "\n"
    check_golden(request, GOLDEN / folder / f"{Path(name).stem}.ast", actual)


@pytest.mark.parametrize("case", CASES, ids=case_id)
def test_program_and_manifest(request, case, monkeypatch):
    folder, domain, scenario = case
    monkeypatch.chdir(DOMAINS / folder)   # paths as a user in that folder gives them
    compiled = compile_files(domain, scenario)
    stem = case_id(case)
    check_golden(request, GOLDEN / folder / f"{stem}.lp",
                 "".join(compiled.programs()))
    check_golden(request, GOLDEN / folder / f"{stem}.json", compiled.manifest_text())


@pytest.mark.parametrize("name", sorted(p.name for p in (GOLDEN / "errors").glob("*.al")))
def test_diagnostics(request, name, monkeypatch):
    monkeypatch.chdir(GOLDEN / "errors")
    with pytest.raises(CompileFailed) as failure:
        compile_files(name)
    rendered = render_all(failure.value.diagnostics.sorted(), failure.value.sources) + "\n"
    check_golden(request, GOLDEN / "errors" / f"{Path(name).stem}.diagnostics", rendered)


def test_manifest_text_reads_back_as_the_manifest():
    """The layout of alc.emit.manifest_text: the manifest's entries and theirs on
    lines of their own, and a list's elements down to the signature's; anything
    deeper on one line; and json reads back what was given."""
    manifest = {"source_map": [{"lines": [1, 2], "span": {"path": 'a "b",\n{c}.al', "line": 1}},
                               {"lines": [3, 3], "span": {"path": "é.al", "line": 2}},
                               {"lines": [4, 5], "span": {"path": 'd "é".al', "line": 3, "column": 1,
                                                          "end_line": 4, "end_column": 2}},
                               {"lines": [True, 6], "span": {"path": "f.al", "line": 5, "column": 1,
                                                             "end_line": 5, "end_column": 2}}],
                "empty": {}, "none": None,
                "signature": {"sorts": [{"name": "b", "objects": []}, {"name": "a", "objects": ["x"]}],
                              "fluents": []}}
    text = manifest_text(manifest)
    assert json.loads(text) == manifest
    assert text.splitlines() == [
        "{",
        '  "empty": {},',
        '  "none": null,',
        '  "signature": {',
        '    "fluents": [],',
        '    "sorts": [',
        '      {"name": "b", "objects": []},',
        '      {"name": "a", "objects": ["x"]}',
        "    ]",
        "  },",
        '  "source_map": [',
        '    {"lines": [1, 2], "span": {"line": 1, "path": "a \\"b\\",\\n{c}.al"}},',
        '    {"lines": [3, 3], "span": {"line": 2, "path": "\\u00e9.al"}},',
        '    {"lines": [4, 5], "span": {"column": 1, "end_column": 2, "end_line": 4, "line": 3,'
        ' "path": "d \\"\\u00e9\\".al"}},',
        '    {"lines": [true, 6], "span": {"column": 1, "end_column": 2, "end_line": 5, "line": 5,'
        ' "path": "f.al"}}',
        "  ]",
        "}",
    ]
    # A source map entry of another shape than alc's is laid out by json, as it is.
    odd = manifest_text({"source_map": [{"lines": {1: "a", 2: "b"}, "span": {}}]})
    assert odd.splitlines()[2] == '    {"lines": {"1": "a", "2": "b"}, "span": {}}'
    for keys in ({1: "a number is no key of a manifest"}, {1: "a", "b": "mixed"}):
        with pytest.raises(TypeError, match="a manifest's keys are strings"):
            manifest_text(keys)
