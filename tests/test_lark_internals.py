"""alc's reach into Lark's internals (alc/lark_internals.py) holds in the Lark
installed: where it does not, alc still parses, with Lark's lexer and tables
rebuilt in every process, so only these tests say that it has become slower."""

import re
from pathlib import Path

import lark
from lark import Lark

from alc import lark_internals, parse, tables

ROOT = Path(__file__).resolve().parents[1]


def test_every_internal_alc_reads_is_there_in_the_parser_alc_uses():
    gone = lark_internals.missing(parse.parser())
    assert not gone, f"Lark {lark.__version__} changed what alc/lark_internals.py reads: {gone}"


def test_every_internal_alc_reads_is_there_in_a_parser_built_afresh():
    fresh = Lark(parse.grammar(), transformer=parse._BUILDER, **parse.LARK_OPTIONS)
    gone = lark_internals.missing(fresh)
    assert not gone, f"Lark {lark.__version__} changed what alc/lark_internals.py reads: {gone}"


def test_the_tables_go_to_json_and_back_to_a_parser_that_scans(tmp_path):
    built = Lark(parse.grammar(), transformer=parse._BUILDER, **parse.LARK_OPTIONS)
    path = str(tmp_path / "parser.json")
    tmp_path.chmod(0o700)
    tables.save(built, path, "key")
    loaded = tables.load(path, "key", parse._BUILDER)
    assert loaded is not None, "Lark's tables did not survive the JSON file"
    assert lark_internals.missing(loaded) == []


def test_lark_is_bounded_below_its_next_major_version():
    major = int(lark.__version__.split(".")[0])
    wanted = re.search(r'"lark>=[\d.]+,<(\d+)"', (ROOT / "pyproject.toml").read_text(encoding="utf-8"))
    assert wanted is not None, "pyproject.toml gives lark no upper bound"
    assert major < int(wanted[1])


def test_a_change_in_lark_is_named(monkeypatch):
    monkeypatch.delattr(Lark, "_load_from_dict")
    monkeypatch.setattr(lark_internals, "TOKEN_SLOTS", frozenset({"type"}))
    gone = lark_internals.missing(parse.parser())
    assert "Lark._load_from_dict" in gone and any(g.startswith("Token.__slots__") for g in gone)
    assert lark_internals.scanner(parse.parser()) is None   # alc.parse falls back to Lark's lexer
