"""Attacks through alc's inputs (issue 14): each test plants or feeds what an
attacker could, and checks that alc neither runs it nor is misled by it."""

from __future__ import annotations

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
