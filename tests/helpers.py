"""Small helpers shared by tests/test_check.py and tests/test_cli.py."""

from __future__ import annotations

import re
import textwrap
from pathlib import Path

from alc.check import Model, check
from alc.diagnostics import Diagnostics
from alc.parse import parse

ROOT = Path(__file__).resolve().parent.parent
DOMAINS = ROOT / "domains"
RESTAURANT = DOMAINS / "restaurant" / "restaurant.al"
RESTAURANT_SCENARIOS = sorted(p for p in (DOMAINS / "restaurant").glob("*.al") if p != RESTAURANT)
BLOCKS = DOMAINS / "blocks" / "blocks.al"
BLOCKS_INSTANCES = sorted(p for p in (DOMAINS / "blocks").glob("*.al") if p != BLOCKS)
TEXTBOOK = DOMAINS / "textbook"
TEXTBOOK_PAIRS = [(TEXTBOOK / "tweety.al", TEXTBOOK / "empty.al"),
                  (TEXTBOOK / "circuit.al", TEXTBOOK / "dark_bulb.al"),
                  (TEXTBOOK / "choices.al", TEXTBOOK / "empty.al")]
# Every shipped (domain, scenario) pair; scenario None is the domain on its own.
SHIPPED = ([(RESTAURANT, None)] + [(RESTAURANT, s) for s in RESTAURANT_SCENARIOS]
           + [(BLOCKS, None)] + [(BLOCKS, s) for s in BLOCKS_INSTANCES] + TEXTBOOK_PAIRS)

DOMAIN_PATH = "domain.al"
SCENARIO_PATH = "scenario.al"


def dedent(text: str) -> str:
    return textwrap.dedent(text).lstrip("\n")


def check_text(domain: str, scenario: str | None = None) -> tuple[Model, Diagnostics]:
    """Parse and check AL text (dedented); the parse must be clean, so that every
    diagnostic returned comes from the checker."""
    diagnostics = Diagnostics()
    domain_doc = parse(dedent(domain), DOMAIN_PATH, diagnostics)
    scenario_doc = parse(dedent(scenario), SCENARIO_PATH, diagnostics) if scenario is not None else None
    assert not diagnostics.items, f"test text does not parse: {located(diagnostics)}"
    model = check(domain_doc, scenario_doc, diagnostics)
    return model, diagnostics


def located(diagnostics) -> list[tuple[str, str, int, int]]:
    """(code, file, line, column) of each diagnostic, in report order."""
    out = []
    for d in diagnostics:
        span = d.span
        out.append((d.code, span.path if span else None, span.line if span else None,
                    span.column if span else None))
    return out


def at(text: str, needle: str, occurrence: int = 0) -> tuple[int, int]:
    """(line, column), 1-based, of the ``occurrence``-th ``needle`` in dedented ``text``."""
    text = dedent(text)
    index = -1
    for _ in range(occurrence + 1):
        index = text.index(needle, index + 1)
    line = text.count("\n", 0, index) + 1
    column = index - (text.rfind("\n", 0, index) + 1) + 1
    return line, column


def write(folder: Path, name: str, text: str) -> Path:
    path = folder / name
    path.write_text(dedent(text), encoding="utf-8")
    return path


# The interface predicates of a compiled program, with the position of their
# argument that names a fluent or an action.
INTERFACE = {"holds": 0, "occurs": 0, "fluent": 1, "action": 1}


def literals_naming_a_fluent(text: str, skip=("relevance", "state"), predicates=INTERFACE) -> list[str]:
    """The positive body literals of holds/2, occurs/2, fluent/2 and action/2 (in
    bodies and conditions) that name their fluent or action, as `holds(f(X), t)`
    does: gringo scans every atom of the predicate for each such literal, so a
    rule per law or per fluent of that shape makes grounding quadratic. The parts
    in ``skip`` are left out: the solver never grounds them. ``predicates`` maps
    each predicate checked to the position of that argument."""
    from clingo import ast

    found: list[str] = []
    part = ["base"]

    def atom_name(term):
        if term.ast_type == ast.ASTType.UnaryOperation:
            term = term.argument
        return (term.name, term.arguments) if term.ast_type == ast.ASTType.Function else (None, ())

    def visit(node, in_body: bool) -> None:
        if node.ast_type == ast.ASTType.Literal and in_body and node.sign == ast.Sign.NoSign \
                and node.atom.ast_type == ast.ASTType.SymbolicAtom:
            name, arguments = atom_name(node.atom.symbol)
            position = predicates.get(name)
            if position is not None and len(arguments) > position \
                    and arguments[position].ast_type != ast.ASTType.Variable:
                found.append(str(node))
        for key in node.child_keys:
            child = getattr(node, key)
            inside = in_body or key in ("body", "condition")
            for item in (child if isinstance(child, ast.ASTSequence) else [child] if child is not None else []):
                if isinstance(item, ast.AST):
                    visit(item, inside)

    def statement(node) -> None:
        if node.ast_type == ast.ASTType.Program:
            part[0] = node.name
        elif part[0] not in skip:
            visit(node, False)

    ast.parse_string(text, statement)
    return found


# Random edits of AL text, for the property and fuzz tests: a character or a token
# put in, a few characters or a word cut out, at a place given as a fraction.
EDIT_PUNCTUATION = [".", ",", ":", "::", "(", ")", "=", "..", "-", "!=", ":-", ":+", "%", "%*",
                    "*%", "\n", " "]
EDIT_KINDS = ["char", "token", "cut", "cut token"]
_WORD = re.compile(r"[A-Za-z0-9_]+|[^\sA-Za-z0-9_]+")


def edit_tokens() -> list[str]:
    from alc.parse import KEYWORDS
    return sorted(KEYWORDS) + EDIT_PUNCTUATION + ["a", "X", "0", "rob1", "door", "is_open", "on"]


def mutate(text: str, kind: str, where: float, token: str, length: int) -> str:
    """``text`` with one edit of ``kind`` (EDIT_KINDS) at ``where`` (0 to 1)."""
    at = int(where * len(text))
    if kind == "char":
        return text[:at] + token[0] + text[at:]
    if kind == "token":
        return text[:at] + token + text[at:]
    if kind == "cut":
        return text[:at] + text[at + length:]
    words = list(_WORD.finditer(text))
    if not words:
        return text
    word = words[min(int(where * len(words)), len(words) - 1)]
    return text[:word.start()] + text[word.end():]
