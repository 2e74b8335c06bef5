"""Lowered rules to the artifact: the ASP program text through Jinja2 templates,
a source map from output lines back to AL spans, and the JSON manifest."""

from __future__ import annotations

import hashlib
import json
import re
import unicodedata
from dataclasses import dataclass, fields

import jinja2

from alc import __version__
from alc.ast import file_name
from alc.check import Model
from alc.lower import Lowered, instance_variables, literal_text
from alc.names import STEP
from alc.schema import manifest_fields

MANIFEST_FORMAT = "alc-manifest"
MANIFEST_VERSION = "1.5"   # 1.1: belief schemas, calibration, the relevance part; 1.2: initial(t), history(t);
                          # 1.3: the externals alc_settling and alc_as_recorded listed with their parts;
                          # 1.4: reasoning (optimised or not, the CR rules and defaults an explanation names);
                          # 1.5: fluent/2 and action/2 in signature, no longer in base
PARTS = [
    {"name": "base", "params": [], "externals": []},
    {"name": "signature", "params": [], "externals": []},
    {"name": "step", "params": [STEP], "externals": []},
    {"name": "initial", "params": [STEP], "externals": []},
    {"name": "history", "params": [STEP], "externals": []},
    {"name": "sequential", "params": [STEP], "externals": ["alc_settling"]},
    {"name": "concurrent", "params": [STEP], "externals": ["alc_settling"]},
    {"name": "check", "params": [STEP], "externals": [f"query({STEP})"]},
    {"name": "cardinality", "params": [STEP], "externals": []},
    {"name": "subset", "params": [STEP], "externals": []},
    {"name": "diagnose", "params": [STEP], "externals": ["alc_as_recorded"]},
    {"name": "diagnose_all", "params": [STEP], "externals": ["alc_as_recorded"]},
    {"name": "relevance", "params": [STEP], "externals": []},
    {"name": "state", "params": [STEP], "externals": []},
    {"name": "interface", "params": [STEP], "externals": []},
]

_ORIGIN = re.compile(r"^% (?P<path>.+?):(?P<line>\d+):(?P<column>\d+): ")


def _environment() -> jinja2.Environment:
    return jinja2.Environment(
        loader=jinja2.PackageLoader("alc", "templates"),
        undefined=jinja2.StrictUndefined,
        autoescape=False,
        trim_blocks=True,
        lstrip_blocks=True,
        keep_trailing_newline=True,
    )


def comment_text(text: str) -> str:
    """``text`` fit to stand in an ASP comment: each character that could end the
    comment or hide what follows it escaped as Python escapes it (``\\n``,
    ``\\x00``, ``\\u2028``): control characters (clingo ends a comment at \\n
    and reads a program only up to its first NUL; \\r and the others end lines for
    editors and for str.splitlines), line and paragraph separators, format
    characters (which reorder or hide text on screen) and lone surrogates (which
    cannot be written). A name from the command line, a file's name, is the
    text an attacker chooses most freely. Printable text is left as it is, so
    ordinary names are written as they were."""
    if text.isprintable():
        return text
    return "".join(_escaped(char) if unicodedata.category(char) in _ESCAPED else char
                   for char in text)


_ESCAPED = frozenset({"Cc", "Cf", "Cs", "Zl", "Zp"})


def _escaped(char: str) -> str:
    code = ord(char)
    return f"\\x{code:02x}" if code < 0x100 else f"\\u{code:04x}" if code < 0x10000 else f"\\U{code:08x}"


def _comment_name(path: str) -> str:
    """How the program's comments name a source file: its last component, escaped."""
    return comment_text(file_name(path))


_ENV = _environment()
_ENV.filters["basename"] = _comment_name
_ENV.filters["comment"] = comment_text


@dataclass(frozen=True)
class Program:
    """One emitted ASP file and where its rules came from."""

    text: str
    source_map: list[dict]


def sha256(text: str) -> str:
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def render_domain(model: Model, lowered: Lowered, relevance=None) -> Program:
    """The domain's program; ``relevance`` (alc.relevance.RelevanceRules) adds the
    parts ``relevance(t)`` and ``state(t)``, which the planner never grounds."""
    text = domain_text(model, lowered, relevance)
    return Program(text, source_map(text, model))


def domain_text(model: Model, lowered: Lowered, relevance=None) -> str:
    """The domain's program without its source map, for a program that is solved
    and not written (lint's probes): the map reads every statement of the files."""
    document = model.domain
    text = _ENV.get_template("domain.lp.j2").render(
        version=__version__, source=_comment_name(document.path), sha256=sha256(document.text),
        **_parts(lowered))
    if relevance is not None:
        text += _ENV.get_template("relevance.lp.j2").render(rules=relevance)
    return text


def render_scenario(model: Model, lowered: Lowered) -> Program:
    document = model.documents[-1]
    text = _ENV.get_template("scenario.lp.j2").render(
        version=__version__, source=_comment_name(document.path), sha256=sha256(document.text),
        domain=_comment_name(model.domain.path), **_parts(lowered))
    return Program(text, source_map(text, model))


def _parts(lowered: Lowered) -> dict:
    """Every field of the lowered rules, by name, for the templates."""
    return {f.name: getattr(lowered, f.name) for f in fields(lowered)}


def source_map(text: str, model: Model) -> list[dict]:
    """For each run of rules under an origin comment, the AL span it came from."""
    spans = {}
    for document in model.documents:
        for item in document.items:
            spans[(_comment_name(item.span.path), item.span.line, item.span.column)] = item.span
        for name in ("sorts", "constants", "predicates"):
            for entry in getattr(model.signature, name).values():
                spans.setdefault((_comment_name(entry.span.path), entry.span.line, entry.span.column), entry.span)
    entries: list[dict] = []
    current = None   # the JSON of the span of the rules under the last origin comment
    for number, line in enumerate(text.split("\n"), start=1):   # lines as clingo counts them
        match = _ORIGIN.match(line)
        if match:
            span = spans.get((match["path"], int(match["line"]), int(match["column"])))
            current = _span_json(span) if span is not None else None
            continue
        if not line.strip() or line.startswith("%") or line.startswith("#"):
            current = None
            continue
        if current is None:
            continue
        if entries and entries[-1]["lines"][1] == number - 1 and entries[-1]["span"] == current:
            entries[-1]["lines"][1] = number
        else:
            entries.append({"lines": [number, number], "span": current})
    return entries


def manifest_text(manifest: dict) -> str:
    """The manifest as JSON text, keys sorted, laid out for reading and diffs: the
    manifest's own entries and theirs each on a line, and the elements of a list
    down to the signature's (a source-map entry, a part, a sort, a fluent); each
    value below that on one line (a belief schema, a span). Built with json's C
    encoder, which ``indent`` turns off: the text of the manifest of 10,000 laws
    took 0.45 s with ``indent=2`` (11 MB), about a fifth of `alc compile`."""
    return _layout(manifest, 0) + "\n"


_ONE_LINE = json.JSONEncoder(sort_keys=True, separators=(", ", ": "), ensure_ascii=True)
_OBJECT_LEVELS, _LIST_LEVELS = 2, 3   # the levels whose objects, and lists, are spread over lines


def _layout(value, level: int) -> str:
    if isinstance(value, dict) and value and level < _OBJECT_LEVELS:
        if not all(isinstance(key, str) for key in value):
            raise TypeError(f"a manifest's keys are strings, not {list(value)!r}")
        keys = sorted(value)
        return _spread("{", [f"{_ONE_LINE.encode(key)}: {_LAYOUTS.get(key, _layout)(value[key], level + 1)}"
                             for key in keys], "}", level)
    if isinstance(value, list) and value and level < _LIST_LEVELS:
        return _spread("[", [_layout(entry, level + 1) for entry in value], "]", level)
    return _ONE_LINE.encode(value)


def _spread(opening: str, entries: list[str], closing: str, level: int) -> str:
    """An object's or list's entries, each on a line of its own at ``level``."""
    inner = "\n" + "  " * (level + 1)
    return opening + inner + ("," + inner).join(entries) + "\n" + "  " * level + closing


def _source_map_layout(value, level: int) -> str:
    """A source map laid out as ``_layout`` lays it out, its entries written here
    rather than each by json's encoder, which builds its C encoder anew at every
    call: 0.02 against 0.12 s for the 29,226 entries of 10,000 laws. An entry of
    another shape than ``source_map`` makes is left to ``_layout``."""
    if not isinstance(value, list) or not value or level >= _LIST_LEVELS:
        return _layout(value, level)
    paths: dict = {}
    entries = []
    for entry in value:
        try:
            lines, span = entry["lines"], entry["span"]
            if type(lines) is not list or len(lines) != 2 or type(span) is not dict:
                raise TypeError
            numbers = (*lines, span["column"], span["end_column"], span["end_line"], span["line"])
            path = span["path"]
            if len(entry) != 2 or len(span) != 5 or type(path) is not str or \
                    any(type(number) is not int for number in numbers):
                raise TypeError
        except (KeyError, TypeError, ValueError):
            entries.append(_layout(entry, level + 1))
            continue
        text = paths.get(path)
        if text is None:
            text = paths[path] = _ONE_LINE.encode(path)
        entries.append('{"lines": [%d, %d], "span": {"column": %d, "end_column": %d, "end_line": %d, '
                       '"line": %d, "path": %s}}' % (*numbers, text))
    return _spread("[", entries, "]", level)


_LAYOUTS = {"source_map": _source_map_layout}


def _span_json(span) -> dict:
    return {"path": file_name(span.path), "line": span.line, "column": span.column,
            "end_line": span.end_line, "end_column": span.end_column}


def reasoning(model: Model) -> dict:
    """What a reader of a history's answer sets needs beyond the signature: whether
    the program is optimised (it has CR rules or defaults) and, for each CR rule and
    default, how an applied instance `alc_appl(name(x..))` reads in an explanation:
    the literal it concludes (a CR rule) or assumes false (a default) in terms of
    the instance's variables, in order. A plain default is never applied: it is
    not among them."""
    rules = []
    for kind, items in (("cr_rule", model.cr_rules), ("default", model.defaults)):
        for checked in items:
            node = checked.node
            if getattr(node, "plain", False):
                continue
            rules.append({"name": node.name.name, "kind": kind, "variables": instance_variables(node),
                          "explains": literal_text(node.head, flip=kind == "default")})
    return {"restoring": model.restoring, "rules": sorted(rules, key=lambda r: r["name"])}


def manifest(model: Model, program_name: str, domain: Program, scenario: tuple[str, Program] | None,
             lowered_scenario: Lowered | None, calibration=None) -> dict:
    """The JSON manifest: format version, source hash, signature, parts, source map,
    and the belief schemas of the actions with their calibration (alc.schema)."""
    sig = model.signature
    document = model.domain
    objects: dict[str, list[str]] = {}
    for constant in sorted(sig.constants.values(), key=lambda c: c.name):
        objects.setdefault(constant.sort, []).append(constant.name)
    sorts = []
    for name in sorted(sig.sorts):
        sort = sig.sorts[name]
        sorts.append({
            "name": name,
            "parents": list(sort.parents),
            "range": list(sort.range) if sort.range else None,
            "objects": objects.get(name, []),
        })
    def predicates(items):
        return [{"name": p.name, "kind": p.kind, "args": list(p.args)}
                for p in sorted(items, key=lambda p: p.name)]
    result = {
        "format": MANIFEST_FORMAT,
        "version": MANIFEST_VERSION,
        "compiler": f"alc {__version__}",
        "name": program_name,
        "source": {"path": file_name(document.path), "sha256": sha256(document.text)},
        "program": {"path": f"{program_name}.lp", "sha256": sha256(domain.text), "parts": PARTS},
        "signature": {
            "sorts": sorts,
            "statics": predicates(sig.statics()),
            "fluents": predicates(sig.fluents()),
            "actions": predicates(sig.actions()),
        },
        "source_map": domain.source_map,
        "scenario": None,
        "reasoning": reasoning(model),
    }
    result.update(manifest_fields(model, calibration))
    if scenario is not None:
        name, program = scenario
        scenario_doc = model.documents[-1]
        result["scenario"] = {
            "source": {"path": file_name(scenario_doc.path), "sha256": sha256(scenario_doc.text)},
            "program": {"path": f"{name}.lp", "sha256": sha256(program.text)},
            "current_step": lowered_scenario.current_step if lowered_scenario else 0,
            "has_goal": bool(model.goals),
            "source_map": program.source_map,
        }
    return result
