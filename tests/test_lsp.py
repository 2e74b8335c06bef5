"""`alc lsp`, driven as an editor drives it: pygls's own client starts
`python -m alc lsp` over stdio and speaks the protocol to it. Diagnostics are
checked by code and range, answers by the names and places they give.

The last part checks ``alc.lsp.Source`` in-process against the compiler: its
incremental parse and check give what a whole-file parse and check give.
"""

from __future__ import annotations

import asyncio
import shutil
import sys
from pathlib import Path

import pytest
from lsprotocol import types
from pygls.lsp.client import LanguageClient

from alc.check import check
from alc.diagnostics import Diagnostics
from alc.lsp import Source
from alc.parse import KEYWORDS, parse

from helpers import DOMAINS, RESTAURANT, ROOT, dedent

TIMEOUT = 20  # seconds for any one exchange: a hung server fails the test, not the run


class Session:
    """One server process and the client talking to it, on an event loop of their own."""

    def __init__(self):
        self.loop = asyncio.new_event_loop()
        self.client = LanguageClient("alc-tests", "0")
        self.published: dict[str, list[types.PublishDiagnosticsParams]] = {}
        self.versions: dict[str, int] = {}

        @self.client.feature(types.TEXT_DOCUMENT_PUBLISH_DIAGNOSTICS)
        def on_diagnostics(params: types.PublishDiagnosticsParams):
            self.published.setdefault(params.uri, []).append(params)

        self.run(self.client.start_io(sys.executable, "-m", "alc", "lsp", cwd=str(ROOT)))
        self.initialized = self.run(self.client.initialize_async(types.InitializeParams(
            capabilities=types.ClientCapabilities(), root_uri=ROOT.as_uri())))
        self.client.initialized(types.InitializedParams())

    def run(self, awaitable):
        return self.loop.run_until_complete(asyncio.wait_for(awaitable, TIMEOUT))

    def wait(self, uri: str, until, timeout: float = TIMEOUT) -> list[types.Diagnostic]:
        """The diagnostics of the first publication for ``uri`` that satisfies ``until``."""
        async def poll():
            while True:
                for params in self.published.get(uri, []):
                    if until(params):
                        return list(params.diagnostics)
                await asyncio.sleep(0.02)
        return self.loop.run_until_complete(asyncio.wait_for(poll(), timeout))

    def open(self, path: Path, text: str | None = None) -> list[types.Diagnostic]:
        uri = path.resolve().as_uri()
        self.versions[uri] = 1
        self.published.pop(uri, None)
        self.client.text_document_did_open(types.DidOpenTextDocumentParams(types.TextDocumentItem(
            uri, "al", 1, path.read_text(encoding="utf-8") if text is None else text)))
        return self.wait(uri, lambda p: p.version == 1)

    def change(self, path: Path, start: tuple[int, int], end: tuple[int, int], text: str):
        uri = path.resolve().as_uri()
        self.versions[uri] += 1
        version = self.versions[uri]
        change = types.TextDocumentContentChangePartial(
            types.Range(types.Position(*start), types.Position(*end)), text)
        self.client.text_document_did_change(types.DidChangeTextDocumentParams(
            types.VersionedTextDocumentIdentifier(version, uri), [change]))
        return self.wait(uri, lambda p: p.version == version)

    def at(self, path: Path, line: int, character: int):
        return types.TextDocumentIdentifier(path.resolve().as_uri()), types.Position(line, character)

    def hover(self, path, line, character) -> types.Hover | None:
        return self.run(self.client.text_document_hover_async(types.HoverParams(*self.at(path, line, character))))

    def definition(self, path, line, character):
        return self.run(self.client.text_document_definition_async(
            types.DefinitionParams(*self.at(path, line, character))))

    def close(self) -> int | None:
        """shutdown, exit, and the server's exit code."""
        try:
            self.run(self.client.shutdown_async(None))
            self.client.exit(None)
            self.run(self.client.stop())
        finally:
            server = self.client._server
            if server is not None and server.returncode is None:
                server.kill()
                self.loop.run_until_complete(server.wait())
            self.loop.close()
        return server.returncode if server is not None else None


@pytest.fixture(scope="module")
def lsp():
    session = Session()
    yield session
    if not session.loop.is_closed():
        session.close()


def where(path: Path, needle: str, occurrence: int = 0) -> tuple[int, int]:
    """The 0-based line and character of a piece of text in a file."""
    lines = path.read_text(encoding="utf-8").splitlines()
    hits = [(n, line.index(needle)) for n, line in enumerate(lines) if needle in line]
    return hits[occurrence]


BROKEN = """\
sorts
  robot, place.
objects
  rob1 : robot.
  a1, a2 : place.
fluents
  basic at(robot, place).
actions
  agent go(robot, place).
laws
  %* 🍽 *% go(R, P) causes att(R, P).
  impossible go(R, P) if at(R, P)
"""


def test_server_announces_its_features(lsp):
    capabilities = lsp.initialized.capabilities
    assert capabilities.hover_provider and capabilities.definition_provider
    assert capabilities.completion_provider is not None
    assert capabilities.document_symbol_provider
    assert capabilities.position_encoding == types.PositionEncodingKind.Utf16


def test_shipped_domain_is_clean(lsp):
    assert lsp.open(RESTAURANT) == []


def test_diagnostics_have_codes_and_utf16_ranges(lsp, tmp_path):
    path = tmp_path / "broken.al"
    path.write_text(BROKEN, encoding="utf-8")
    found = lsp.open(path)
    by_code = {d.code: d for d in found}
    assert set(by_code) == {"C103", "S102"}
    undeclared = by_code["C103"]
    # `att` stands after a comment holding one character outside the BMP: two
    # UTF-16 code units, so the column is one more than Python's index.
    index = BROKEN.splitlines()[10].index("att")
    end = index + 1 + len("att(R, P)")
    assert undeclared.range == types.Range(types.Position(10, index + 1), types.Position(10, end))
    assert undeclared.source == "alc"
    assert undeclared.severity == types.DiagnosticSeverity.Error
    assert "help: did you mean `at`?" in undeclared.message
    assert by_code["S102"].range.start.line == 11


def test_an_edit_is_rechecked(lsp, tmp_path):
    path = tmp_path / "broken.al"
    path.write_text(BROKEN, encoding="utf-8")
    lsp.open(path)
    index = BROKEN.splitlines()[10].index("att") + 1
    found = lsp.change(path, (10, index), (10, index + 3), "at")  # UTF-16 positions
    assert [d.code for d in found] == ["S102"]
    found = lsp.change(path, (11, 33), (11, 33), ".\n")
    assert found == []
    found = lsp.change(path, (0, 0), (0, 0), "\n\n% two lines above everything\n")
    assert found == []
    index = BROKEN.splitlines()[10].replace("att", "at").index("at(R, P).") + 1
    found = lsp.change(path, (13, index), (13, index + 2), "a")  # causes at(R, P) -> a(R, P)
    assert [(d.code, d.range.start.line) for d in found] == [("C103", 13)]


def test_hover_shows_the_declaration(lsp):
    lsp.open(RESTAURANT)
    line, character = where(RESTAURANT, "move(R, L) causes has_location(R, L).")
    hover = lsp.hover(RESTAURANT, line, character + len("move(R, L) causes ") + 2)
    text = hover.contents.value
    assert "basic fluent has_location(thing, location)" in text
    declared = where(RESTAURANT, "basic has_location(")[0] + 1
    assert f"declared at restaurant.al:{declared}" in text
    assert hover.range.start == types.Position(line, character + len("move(R, L) causes "))
    hover = lsp.hover(RESTAURANT, line, character + 1)
    assert "agent action move(robot, location)" in hover.contents.value
    assert lsp.hover(RESTAURANT, *where(RESTAURANT, "agent open(robot, door).")) is None  # a keyword
    line, character = where(RESTAURANT, "agent open(robot, door).")
    assert "sort door :: location, place" in lsp.hover(RESTAURANT, line, character + 18).contents.value


def test_hover_on_a_variable_shows_its_inferred_sort(lsp):
    lsp.open(RESTAURANT)
    line, character = where(RESTAURANT, "move(R, L) causes has_location(R, L).")
    assert "variable R : robot" in lsp.hover(RESTAURANT, line, character + 5).contents.value
    line, character = where(RESTAURANT, "-in_hand(R, O2) if in_hand(R, O1), O1 != O2.")
    assert "variable O2 : object" in lsp.hover(RESTAURANT, line, character + 12).contents.value


def test_definition_of_sorts_fluents_actions_objects(lsp):
    lsp.open(RESTAURANT)
    uri = RESTAURANT.resolve().as_uri()
    cases = [("impossible open(R, D) if is_open(D).", "impossible open(R, D) if ", "basic is_open(door)."),
             ("impossible open(R, D) if is_open(D).", "impossible ", "agent open(robot, door)."),
             ("connected(a1, a2).", "connected(", "a1, a2, a3, a4 : area."),
             ("agent open(robot, door).", "agent open(robot, ", "room, area, door, floor :: location.")]
    for statement, before, declaration in cases:
        line, character = where(RESTAURANT, statement)
        location = lsp.definition(RESTAURANT, line, character + len(before))
        assert location.uri == uri
        assert location.range.start.line == where(RESTAURANT, declaration)[0], statement


def test_scenario_is_checked_with_its_domain(lsp, tmp_path):
    domain = tmp_path / "restaurant.al"
    shutil.copy(RESTAURANT, domain)
    scenario = tmp_path / "scene.al"
    text = dedent("""
        objects
          ds2 : dish.
        initially
          has_location(rob1, a1).
          has_locaton(ds2, a4).
        goal
          in_hand(rob1, ds2).
        """)
    found = lsp.open(scenario, text)
    assert [(d.code, d.range.start.line) for d in found] == [("C103", 4)]
    location = lsp.definition(scenario, 3, 4)
    assert location.uri == domain.resolve().as_uri()
    assert location.range.start.line == where(domain, "basic has_location(")[0]
    hover = lsp.hover(scenario, 6, 4)
    assert "basic fluent in_hand(robot, object)" in hover.contents.value
    assert "object ds2 : dish" in lsp.hover(scenario, 6, 16).contents.value


def test_scenario_of_a_broken_domain_says_where_the_domain_is_broken(lsp, tmp_path):
    domain = tmp_path / "restaurant.al"
    text = RESTAURANT.read_text(encoding="utf-8")
    broken = text.replace("causes has_location(R, L).", "causes has_locaton(R, L).", 1)
    assert broken != text
    domain.write_text(broken, encoding="utf-8")
    line, column = where(domain, "has_locaton")
    scenario = tmp_path / "scene.al"
    found = lsp.open(scenario, "initially\n  has_location(rob1, a1).\n")
    assert [(d.code, d.range.start.line, d.range.start.character) for d in found] == [("H104", 0, 0)]
    assert f"restaurant.al:{line + 1}:{column + 1}: C103" in found[0].message
    related = found[0].related_information[0].location
    assert related.uri == domain.resolve().as_uri() and related.range.start.line == line
    # Mended in the editor, the domain takes the note away from the scenario.
    lsp.open(domain)
    start = (line, column)
    lsp.change(domain, start, (line, column + len("has_locaton")), "has_location")
    uri = scenario.resolve().as_uri()
    assert lsp.wait(uri, lambda p: len(p.diagnostics) == 0) == []


def test_scenario_without_a_domain_is_checked_for_syntax_only(lsp, tmp_path):
    found = lsp.open(tmp_path / "lonely.al", "initially\n  at(rob1, a1)\n")
    assert [d.code for d in found if d.code] == ["S102"]
    assert any("no domain found" in d.message for d in found)


def test_completion_offers_names_with_kinds_and_keywords(lsp):
    lsp.open(RESTAURANT)
    line, _ = where(RESTAURANT, "move(R, L) causes has_location(R, L).")
    result = lsp.run(lsp.client.text_document_completion_async(
        types.CompletionParams(*lsp.at(RESTAURANT, line, 2))))
    kinds = {item.label: item.kind for item in result.items}
    assert KEYWORDS <= set(kinds)
    assert kinds["has_location"] == types.CompletionItemKind.Field
    assert kinds["move"] == types.CompletionItemKind.Function
    assert kinds["connected"] == types.CompletionItemKind.Constant
    assert kinds["rob1"] == types.CompletionItemKind.EnumMember
    assert kinds["robot"] == types.CompletionItemKind.Class
    assert kinds["R"] == types.CompletionItemKind.Variable
    details = {item.label: item.detail for item in result.items}
    assert details["has_location"] == "basic fluent has_location(thing, location)"


def test_document_symbols_outline_the_domain(lsp):
    lsp.open(RESTAURANT)
    symbols = lsp.run(lsp.client.text_document_document_symbol_async(
        types.DocumentSymbolParams(types.TextDocumentIdentifier(RESTAURANT.resolve().as_uri()))))
    assert [s.name for s in symbols] == ["sorts", "objects", "statics", "fluents", "actions",
                                         "laws", "defaults"]
    sections = {s.name: s for s in symbols}
    fluents = {c.name: c for c in sections["fluents"].children}
    assert fluents["has_location"].kind == types.SymbolKind.Field
    assert fluents["has_location"].selection_range.start.line == where(RESTAURANT, "basic has_location(")[0]
    assert {c.kind for c in sections["sorts"].children} == {types.SymbolKind.Class}
    laws = sections["laws"].children
    line = where(RESTAURANT, "open(R, D) causes is_open(D) if -locked(D).")[0]
    causal = next(s for s in laws if s.range.start.line == line)
    assert causal.name == "open(R, D) causes is_open(D) if -locked(D)."
    assert causal.detail == "causal law"
    details = {s.detail for s in laws}
    assert {"state constraint", "executability condition", "constraint", "CR rule: classify: is_a(O, C) :+ object(O)."} <= details
    defaults = sections["defaults"].children
    assert [s.detail.split(":")[0] for s in defaults] == ["default", "default", "preference"]
    assert sections["laws"].range.end.line >= laws[-1].range.end.line


def test_lint_warnings_follow_the_compilers_diagnostics(lsp, tmp_path):
    # Written by hand, not read off alc.lint: nothing takes the sort `spare` (W101
    # unused-sort), nothing mentions the fluent `idle` (W103 unused-fluent) or the
    # action `wait` (W104 unused-action).
    path = tmp_path / "unused.al"
    text = dedent("""
        sorts
          robot, place, spare.
        objects
          rob1 : robot.
          a1, a2 : place.
        fluents
          basic at(robot, place).
          basic idle(robot).
        actions
          agent go(robot, place).
          agent wait(robot).
        laws
          go(R, P) causes at(R, P).
          -at(R, P2) if at(R, P1), P1 != P2.
        """)
    path.write_text(text, encoding="utf-8")
    uri = path.resolve().as_uri()
    lsp.open(path)
    expected = {"W101", "W103", "W104"}
    found = lsp.wait(uri, lambda p: expected <= {d.code for d in p.diagnostics})
    assert expected <= {d.code for d in found}
    assert all(d.severity == types.DiagnosticSeverity.Warning for d in found if d.code.startswith("W"))


def test_shutdown_and_exit_end_the_server():
    session = Session()
    assert session.open(RESTAURANT) == []
    assert session.close() == 0


# --- the incremental Source against the compiler --------------------------------

def whole(domain: str, path: str, scenario: str | None = None, scenario_path: str | None = None):
    diagnostics = Diagnostics()
    document = parse(domain, path, diagnostics)
    other = parse(scenario, scenario_path, diagnostics) if scenario is not None else None
    check(document, other, diagnostics)
    own = scenario_path or path
    return [d for d in diagnostics.sorted() if d.span is None or d.span.path == own]


@pytest.mark.parametrize("domain", [DOMAINS / "restaurant" / "restaurant.al", DOMAINS / "blocks" / "blocks.al"],
                         ids=lambda p: p.stem)
def test_source_checks_shipped_files_as_the_compiler_does(domain):
    text = domain.read_text(encoding="utf-8")
    source = Source(str(domain))
    source.update(text)
    assert source.is_domain and source.check() == whole(text, str(domain)) == []
    for scenario in sorted(domain.parent.glob("*.al")):
        if scenario != domain:
            other = Source(str(scenario))
            other.update(scenario.read_text(encoding="utf-8"))
            assert not other.is_domain
            assert other.check(source) == whole(text, str(domain), other.text, str(scenario))


# Typing mistakes and edits: a period left out before a statement and before a
# section, `:-` for `if`, a misspelt name, a keyword as a name, lines added above
# laws, a declaration changed (its laws are re-checked), an unfinished statement.
EDITS = [
    ("  size.\n", "  size\n"),
    ("wheel_count = 0..4.", "wheel_count = 0..4 :- "),
    ("basic is_open(door).", "basic is_open(door)"),
    ("move(R, L) causes has_location(R, L).", "move(R, L) causes has_locaton(R, L)."),
    ("  d2 : door.", "  goal : door."),
    ("pickup(R, O) causes in_hand(R, O).", "pickup(R, O) causes in_hand(R, O) :- ok."),
    ("lock(D) causes locked(D).", "lock(D) causes locked(D"),
    ("  connected(a1, a2).", "\n\n  connected(a1, a9).\n  Connected(a2, a1)."),
    ("  exogenous lock(door).", "  agent lock(door, door)."),
    ("  basic is_open(door).", "  defined is_open(door)."),
    ("  object :: inanimate.", "  object :: inanimate, color."),
    ("  classify: is_a", "  classify: initially is_a"),
    ("  lock(D) causes -is_open(D).\n", "  lock(D) causes -is_open(D).\n  is_open(D) if"),
    # the signature under laws that name neither the sort nor the object changed
    ("  a1, a2, a3, a4 : area.", "  a1, a2, a3, a4 : color."),
    ("  white, brown : color.", "  white, brown : size."),
    ("  wheel_count = 0..4.", "  wheel_count = 0..3."),
    ("  table, chair, dish :: object.", "  table, chair :: object.\n  dish."),
    ("  area, door :: place. ", "  area :: place. "),
]


def test_source_keeps_reporting_misplaced_statements_after_signature_edits():
    # Initial facts, history and goals in a domain file are errors (C134) that the
    # declarations report; after an edit to the signature, the chunks that hold
    # them are checked again against the new model, and must still say so.
    text = RESTAURANT.read_text(encoding="utf-8") + (
        "\ninitially\n  in_hand(rob1, ds1).\nhistory\n  hpd(move(rob1, a2), 0).\ngoal\n  is_open(d2).\n")
    source = Source(str(RESTAURANT))
    source.update(text)
    assert [d.code for d in source.check()] == ["C134"] * 3
    for old, new in [("  rob1 : robot.", "  rob1, rob2 : robot."), ("  basic is_open(door).", "  defined is_open(door)."),
                     ("", "")]:
        edited = text.replace(old, new) if old else text
        source.update(edited)
        assert source.check() == whole(edited, str(RESTAURANT)), (old, new)


def test_source_follows_edits_as_the_compiler_does():
    text = RESTAURANT.read_text(encoding="utf-8")
    source = Source(str(RESTAURANT))
    source.update(text)
    source.check()
    for old, new in EDITS + [("", "")]:
        assert text.count(old) == 1 or not old
        edited = text.replace(old, new)
        source.update(edited)
        assert source.check() == whole(edited, str(RESTAURANT)), (old, new)


def test_a_linter_that_does_not_import_stops_the_server_at_start(monkeypatch):
    """alc.lint is part of alc: a broken install is an error at start-up, not an
    editor left without warnings and no word of why."""
    from alc.lsp import server

    monkeypatch.setitem(sys.modules, "alc.lint", None)   # `import alc.lint` raises ImportError
    with pytest.raises(ImportError):
        server.serve()


def test_an_exception_is_checked_with_the_defaults_and_leads_to_its_default(lsp, tmp_path):
    path = tmp_path / "tea.al"
    path.write_text(dedent("""
        sorts
          person.
        objects
          mary : person.
        statics
          likes_tea(person).
        defaults
          plain tea: likes_tea(P) if person(P).
          except tea(mary).
          except coffee(mary).
    """), encoding="utf-8")
    found = lsp.open(path)
    assert [(d.code, d.range.start.line) for d in found] == [("C142", where(path, "except coffee")[0])]
    line, character = where(path, "except tea(mary)")
    location = lsp.definition(path, line, character + len("except "))
    assert location.range.start.line == where(path, "plain tea:")[0]
