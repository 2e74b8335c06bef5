"""Small helpers shared by tests/test_check.py and tests/test_cli.py."""

from __future__ import annotations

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
