"""`alc lsp` under hostile or heavy input: files beside a scenario that are not
regular files, positions no document has, and documents large enough that
checking them takes seconds. Every request gets an answer, and soon.
"""

from __future__ import annotations

import asyncio
import concurrent.futures
import os
import re
import shutil
import time
import uuid
from pathlib import Path

import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st
from lsprotocol import types
from pygls.exceptions import JsonRpcException

from alc.lsp import Source
from alc.lsp.source import mask
from alc.parse import KEYWORDS

from helpers import BLOCKS, EDIT_KINDS, RESTAURANT, TEXTBOOK, edit_tokens, mutate
from test_lsp import Session, where

RETURN_DISH = RESTAURANT.parent / "return_dish.al"


@pytest.fixture(scope="module")
def session():
    # One server for the module: starting one takes seconds on a loaded machine.
    opened = Session()
    yield opened
    if not opened.loop.is_closed():
        opened.close()


def _request(session: Session, method: str, params: dict, timeout: float = 10):
    """Send a request as raw JSON and wait for its answer. pygls's client builds
    typed requests, whose positions cannot be negative, so this registers the
    answer's future as its send_request does and sends the dict itself."""
    protocol = session.client.protocol
    msg_id = str(uuid.uuid4())
    future: concurrent.futures.Future = concurrent.futures.Future()
    protocol._request_futures[msg_id] = future
    protocol._result_types[msg_id] = protocol.get_result_type(method)
    protocol._send_data({"jsonrpc": "2.0", "id": msg_id, "method": method, "params": params})
    return session.loop.run_until_complete(asyncio.wait_for(asyncio.wrap_future(future, loop=session.loop), timeout))


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="no FIFOs on this platform")
def test_a_fifo_beside_a_scenario_does_not_hang_the_server(session, tmp_path):
    # The server looks for the scenario's domain among the .al files beside it and
    # used to open each to see whether it declares sorts: a FIFO blocks that open
    # until a writer comes, which never happens.
    shutil.copy(RESTAURANT, tmp_path / "restaurant.al")
    scenario = tmp_path / "return_dish.al"
    shutil.copy(RETURN_DISH, scenario)
    os.mkfifo(tmp_path / "zz.al")
    diagnostics = session.open(scenario)
    # checked with its domain (no "no domain found" note), and the server still answers
    assert diagnostics == []
    line, character = where(scenario, "has_location(rob1")
    hover = session.hover(scenario, line, character + len("has_location("))
    assert hover is not None and "object rob1 : robot" in hover.contents.value


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="no FIFOs on this platform")
def test_a_fifo_that_is_the_only_candidate_domain_is_no_domain(session, tmp_path):
    scenario = tmp_path / "return_dish.al"
    shutil.copy(RETURN_DISH, scenario)
    os.mkfifo(tmp_path / "restaurant.al")
    diagnostics = session.open(scenario)
    assert [d.severity for d in diagnostics] == [types.DiagnosticSeverity.Information]


@pytest.mark.parametrize("method", [types.TEXT_DOCUMENT_HOVER, types.TEXT_DOCUMENT_DEFINITION,
                                    types.TEXT_DOCUMENT_COMPLETION])
def test_a_negative_position_gets_an_error_response(session, method):
    session.open(RESTAURANT)
    params = {"textDocument": {"uri": RESTAURANT.resolve().as_uri()},
              "position": {"line": -1, "character": -5}}
    with pytest.raises(JsonRpcException) as raised:
        _request(session, method, params)
    assert raised.value.code == -32602   # JSON-RPC's invalid params
    # and the server goes on answering
    line, character = where(RESTAURANT, "rob1 : robot")
    assert _request(session, method, dict(params, position={"line": line, "character": character}))


def test_positions_beyond_the_document_get_an_empty_answer(session):
    session.open(RESTAURANT)
    uri = RESTAURANT.resolve().as_uri()
    for line, character in [(10**6, 0), (0, 10**6), (2**31 - 1, 2**31 - 1)]:
        where = {"textDocument": {"uri": uri}, "position": {"line": line, "character": character}}
        assert _request(session, types.TEXT_DOCUMENT_HOVER, where) is None
        assert _request(session, types.TEXT_DOCUMENT_DEFINITION, where) is None
    where = {"textDocument": {"uri": uri}, "position": {"line": 2**31, "character": 0}}
    with pytest.raises(JsonRpcException):
        _request(session, types.TEXT_DOCUMENT_HOVER, where)


def test_a_request_on_a_document_that_is_not_open_gets_an_empty_answer(session, tmp_path):
    where = {"textDocument": {"uri": (tmp_path / "nowhere.al").as_uri()},
             "position": {"line": 0, "character": 0}}
    assert _request(session, types.TEXT_DOCUMENT_HOVER, where) is None
    assert _request(session, types.TEXT_DOCUMENT_DOCUMENT_SYMBOL,
                    {"textDocument": where["textDocument"]}) is None


def _big_domain(laws: int) -> str:
    from bench.gen import domain
    return domain(laws)


def test_requests_are_answered_while_a_large_document_is_checked(session, tmp_path):
    # Checking a document runs in a worker thread: a hover sent right after an edit
    # that makes every law be checked again is answered (from the last check)
    # before that check ends, instead of waiting for it.
    text = _big_domain(3000)
    path = tmp_path / "big.al"
    path.write_text(text, encoding="utf-8")
    started = time.perf_counter()
    assert session.open(path) == []
    opened = time.perf_counter() - started
    lines = text.split("\n")
    row = next(n for n, line in enumerate(lines) if line.endswith("_item, m0_spot :: thing."))
    column = lines[row].index(":: thing.") + len(":: thing")
    uri = path.resolve().as_uri()
    session.versions[uri] += 1
    version = session.versions[uri]
    session.client.text_document_did_change(types.DidChangeTextDocumentParams(
        types.VersionedTextDocumentIdentifier(version, uri),
        [types.TextDocumentContentChangePartial(types.Range(types.Position(row, column),
                                                            types.Position(row, column)), ", worker")]))
    sent = time.perf_counter()
    hover = session.hover(path, row, 2)
    answered = time.perf_counter() - sent
    checked = session.published.get(uri, [])
    assert hover is not None
    # On a quiet machine the re-check can end before the hover's answer arrives;
    # then the answer must still have come in a fraction of a whole check's time.
    assert not any(p.version == version for p in checked) or answered < opened / 4, \
        f"the hover waited for the check ({answered:.2f} s; opening took {opened:.2f} s)"
    session.wait(uri, lambda p: p.version == version, timeout=60)


# --- the server's incremental check against the compiler's, on random edits ------

# ALC_LSP_EXAMPLES=2000 pytest tests/test_lsp_robust.py -k edits  runs a longer search.
EXAMPLES = int(os.environ.get("ALC_LSP_EXAMPLES", "20"))
PAIRS = [(RESTAURANT, None), (RESTAURANT, RETURN_DISH), (RESTAURANT, RESTAURANT.parent / "locked_door.al"),
         (BLOCKS, None), (BLOCKS, BLOCKS.parent / "sussman.al"),
         (TEXTBOOK / "circuit.al", None), (TEXTBOOK / "circuit.al", TEXTBOOK / "dark_bulb.al")]
# A keyword glued to a name at the start of a statement (`basicn.`) lexes as the
# keyword and the name where a section begins, and as one name after another
# statement: alc.parse's contextual lexer, not the server, tells them apart, so a
# chunk that starts with one parses where the whole file does not. Left out here
# (a defect of the lexer; see docs/security.md).
_GLUED = re.compile(r"(?m)^[ \t]*(?:" + "|".join(sorted(KEYWORDS)) + r")[A-Za-z0-9_]")

edits = st.lists(st.tuples(st.sampled_from(EDIT_KINDS), st.floats(0, 1),
                           st.sampled_from(edit_tokens() + list("aX0_(.")), st.integers(1, 12),
                           st.booleans()),
                 min_size=1, max_size=6)


def _located(diagnostics) -> list[tuple]:
    return [(d.code, d.span) for d in diagnostics]


@settings(max_examples=EXAMPLES, deadline=None, derandomize="ALC_LSP_EXAMPLES" not in os.environ,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
@given(pair=st.sampled_from(PAIRS), changes=edits)
def test_random_edits_are_checked_as_the_compiler_checks(pair, changes):
    # As the server holds them: one Source per file, updated edit after edit, the
    # scenario checked with its domain; each state against a whole-file parse and
    # check of the same texts.
    from test_lsp import whole

    domain_path, scenario_path = pair
    texts = {domain_path: domain_path.read_text(encoding="utf-8")}
    if scenario_path is not None:
        texts[scenario_path] = scenario_path.read_text(encoding="utf-8")
    sources = {path: Source(str(path)) for path in texts}
    for path, text in texts.items():
        sources[path].update(text)
    sources[domain_path].check()
    for change in changes:
        target = scenario_path if scenario_path is not None and change[4] else domain_path
        texts[target] = mutate(texts[target], *change[:4])
        assume(not any(_GLUED.search(mask(text)) for text in texts.values()))
        domain = sources[domain_path]
        domain.update(texts[domain_path])
        assert _located(domain.check()) == _located(whole(texts[domain_path], str(domain_path)))
        if scenario_path is not None:
            scenario = sources[scenario_path]
            scenario.update(texts[scenario_path])
            if not scenario.is_domain and domain.is_domain:
                assert _located(scenario.check(domain)) == _located(
                    whole(texts[domain_path], str(domain_path), texts[scenario_path], str(scenario_path)))
