"""The pygls side of `alc lsp`: documents in, diagnostics and answers out.

Open documents are held as ``Source``s and re-checked on every change, in a
worker thread, so that requests are answered while a large file is checked. A scenario
(a file that declares no sorts, statics, fluents or actions) is checked with its
domain: the one .al file beside it that does declare them, read from the editor
if it is open there and from disk otherwise (a regular file only: a FIFO would
block the read for good). Lint warnings, when ``alc.lint`` is
installed, follow the compiler's diagnostics once the text has been quiet for a
moment: as it changes, the rules that need no solving; on save, all of them. Lint
runs in a worker process, forked before the server starts its threads, so that
linting a large file never holds the interpreter against the next re-check.

pygls keeps positions in the editor's units (UTF-16 code units unless the client
offers another encoding); alc counts characters. ``_Positions`` converts.
"""

from __future__ import annotations

import asyncio
import copy
import logging
import multiprocessing
import os
import stat
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from lsprotocol import types
from pygls.exceptions import JsonRpcException
from pygls.lsp.server import LanguageServer
from pygls.protocol import LanguageServerProtocol
from pygls.uris import from_fs_path, to_fs_path

from alc import __version__, ast
from alc.diagnostics import ERROR, RULES, WARNING, Diagnostic
from alc.lsp import features
from alc.lsp.source import Source, declares_signature

logger = logging.getLogger(__name__)
LINT_DELAY = 0.3  # seconds of quiet before lint runs on the latest text
_SEVERITY = {ERROR: types.DiagnosticSeverity.Error, WARNING: types.DiagnosticSeverity.Warning}
_SYMBOL = {"section": types.SymbolKind.Namespace, "sort": types.SymbolKind.Class,
           "object": types.SymbolKind.EnumMember, "static": types.SymbolKind.Constant,
           "fluent": types.SymbolKind.Field, "action": types.SymbolKind.Function,
           "law": types.SymbolKind.Operator, "rule": types.SymbolKind.Key}
_COMPLETION = {"keyword": types.CompletionItemKind.Keyword, "sort": types.CompletionItemKind.Class,
               "object": types.CompletionItemKind.EnumMember,
               "static": types.CompletionItemKind.Constant, "fluent": types.CompletionItemKind.Field,
               "action": types.CompletionItemKind.Function,
               "variable": types.CompletionItemKind.Variable}


def _lint(text: str, path: str, domain_text, domain_path, semantic: bool) -> list[Diagnostic]:
    """alc.lint's diagnostics of one document (run in the lint worker)."""
    from alc.lint import lint_source

    return lint_source(text, path, domain_text, domain_path, semantic=semantic)


def _quiet() -> None:
    # The worker shares the server's stdin and stdout, which carry the protocol.
    devnull = os.open(os.devnull, os.O_RDWR)
    os.dup2(devnull, 0)
    os.dup2(devnull, 1)


class Linter:
    """``alc.lint`` in a process of its own where the platform forks, else in a thread."""

    def __init__(self):
        self.pool = None
        if "fork" in multiprocessing.get_all_start_methods():
            self.pool = multiprocessing.get_context("fork").Pool(1, initializer=_quiet)

    async def lint(self, *args) -> list[Diagnostic]:
        loop = asyncio.get_running_loop()
        if self.pool is None:
            return await loop.run_in_executor(None, _lint, *args)
        # Callbacks, not a thread blocked on the result: a pool terminated at
        # shutdown leaves this pending, and nothing for the interpreter to join.
        future = loop.create_future()

        def settle(method, value):
            if not future.done():
                method(value)

        self.pool.apply_async(
            _lint, args,
            callback=lambda value: loop.call_soon_threadsafe(settle, future.set_result, value),
            error_callback=lambda error: loop.call_soon_threadsafe(settle, future.set_exception, error))
        return await future

    def close(self) -> None:
        if self.pool is not None:
            self.pool.terminate()
            self.pool = None


class _Protocol(LanguageServerProtocol):
    """pygls's protocol, answering a request whose parameters it cannot read (a
    negative position, a missing field) with an error response: pygls itself only
    logs it, and the client waits for an answer that never comes."""

    def structure_message(self, data):
        try:
            return super().structure_message(data)
        except JsonRpcException as error:
            if isinstance(data, dict) and "method" in data and data.get("id") is not None:
                self._send_response(data["id"], None, error.to_response_error())
            raise


class AlcServer(LanguageServer):
    """Documents are checked one at a time in a worker thread, which alone updates
    the open ``Source``s (``open``); requests are answered on the event loop from
    a copy of each taken when its last check ended (``views``), so a document that
    takes seconds to check delays no hover or completion."""

    def __init__(self, linter: Linter | None = None):
        super().__init__("alc", __version__, protocol_cls=_Protocol,
                         text_document_sync_kind=types.TextDocumentSyncKind.Incremental)
        self.linter = linter
        self._lint_wanted: dict[str, tuple] = {}   # uri -> the latest lint asked for
        self._linting = False
        self.open: dict[str, Source] = {}          # by path; the checker's
        self.views: dict[str, Source] = {}         # by path; the requests'
        self.uris: dict[str, str] = {}             # path -> uri
        self.versions: dict[str, int | None] = {}  # uri -> the version last checked
        self._disk: dict[tuple[str, bool], tuple[tuple, Source | bool]] = {}
        self._checked_against: dict[str, tuple] = {}  # scenario path -> (domain path, version, H104 message)
        self._domain_errors: dict[str, tuple[str, list[Diagnostic]]] = {}  # path -> (text, errors)
        self._check_wanted: dict[str, bool] = {}   # uri -> whether lint should solve too
        self._checking = False
        self._checker = ThreadPoolExecutor(1, thread_name_prefix="alc-check")

    # --- documents ---------------------------------------------------------

    def refresh(self, uri: str, semantic: bool = False) -> None:
        """Ask for an open document's latest text to be checked and published."""
        self._check_wanted[uri] = self._check_wanted.get(uri, False) or semantic
        if not self._checking:
            self._checking = True
            asyncio.get_running_loop().create_task(self._check_all())

    async def _check_all(self) -> None:
        """Check the latest text of each document asked for, one at a time, in the
        worker; publish each result from the loop."""
        loop = asyncio.get_running_loop()
        try:
            while self._check_wanted:
                uri, semantic = self._check_wanted.popitem()
                document = self.workspace.text_documents.get(uri)
                if document is None:   # closed meanwhile
                    continue
                path = to_fs_path(uri) or uri
                self.uris[path] = uri
                source = self.open.setdefault(path, Source(path))
                try:
                    results = await loop.run_in_executor(
                        self._checker, self._check, source, document.source, document.version, semantic)
                except Exception:
                    logger.exception("checking %s failed", path)
                    continue
                for result in results:
                    self._publish(*result)
        finally:
            self._checking = False

    def _check(self, source: Source, text: str, version, semantic: bool) -> list[tuple]:
        """In the worker: take the new text, check it and the open scenarios of a
        domain whose declarations changed; what to publish for each."""
        source.update(text)
        results = [self.check(source, version, semantic)]
        if source.is_domain:
            path = source.path
            for other, scenario in list(self.open.items()):
                if other != path and not scenario.is_domain and \
                        Path(other).parent == Path(path).parent and \
                        self._checked_against.get(other) != \
                        (path, source.version, self._broken_domain_message(source)):
                    results.append(self.check(scenario, self.versions.get(self.uris[other]), False))
        return results

    def close(self, uri: str) -> None:
        """Forget a closed document, and clear its diagnostics."""
        path = to_fs_path(uri) or uri
        self.open.pop(path, None)
        self.views.pop(path, None)
        self.versions.pop(uri, None)
        self._check_wanted.pop(uri, None)
        self.text_document_publish_diagnostics(types.PublishDiagnosticsParams(uri, []))

    def domain_of(self, source: Source, sources: dict[str, Source] | None = None) -> Source | None:
        """The domain a scenario is checked with: the one declaring file beside it,
        among ``sources`` (default: the checker's) if open there, else on disk."""
        if source.is_domain:
            return None
        sources = self.open if sources is None else sources
        folder = Path(source.path).parent
        try:
            names = sorted(n for n in os.listdir(folder) if n.endswith(".al"))
        except OSError:
            return None
        found = []
        for name in names:
            path = str(folder / name)
            if path == source.path:
                continue
            if path in sources:
                if sources[path].is_domain:
                    found.append(sources[path])
            elif self._on_disk(path, parse=False):
                found.append(self._on_disk(path, parse=True))
        return found[0] if len(found) == 1 and found[0] is not None else None

    def _on_disk(self, path: str, parse: bool):
        """Whether a closed file is a domain, or (``parse``) its ``Source``; cached
        while its size and modification time stay the same. Only a regular file is
        read: opening a FIFO would wait for a writer for good, and a device or a
        folder holds no AL."""
        try:
            status = os.stat(path)
        except OSError:
            return None
        if not stat.S_ISREG(status.st_mode):
            return None
        key = (status.st_mtime_ns, status.st_size, parse)
        cached = self._disk.get((path, parse))
        if cached is not None and cached[0] == key:
            return cached[1]
        text = _read_regular(path)
        if text is None:
            return None
        if parse:
            value = Source(path)
            value.update(text)
        else:
            value = declares_signature(text)
        self._disk[(path, parse)] = (key, value)
        return value

    def check(self, source: Source, version: int | None, semantic: bool) -> tuple:
        """In the worker: check an open document (held, though the loop may close it
        meanwhile); what ``_publish`` takes."""
        path = source.path
        domain = self.domain_of(source)
        notes = []
        if source.is_domain:
            found = source.check()
            self._domain_errors[path] = (source.text, [d for d in found if d.severity == ERROR])
        elif domain is not None:
            found = source.check(domain)
            message = self._broken_domain_message(domain)
            if message is not None:
                notes.append(self._broken_domain_note(domain, message))
            self._checked_against[path] = (domain.path, domain.version, message)
        else:
            found = source.syntax()
            notes.append(types.Diagnostic(
                types.Range(types.Position(0, 0), types.Position(0, 0)),
                "no domain found for this scenario: put exactly one .al file that declares "
                "sorts, fluents and actions in the same folder; only the syntax is checked",
                severity=types.DiagnosticSeverity.Information, source="alc"))
        # A shallow copy holds still: update and check give the Source new lists
        # and dicts rather than change the ones it has.
        view = copy.copy(source)
        domain_view = copy.copy(domain) if domain is not None else None
        return source, view, domain_view, version, found, notes, semantic

    def _publish(self, source: Source, view: Source, domain: Source | None, version,
                 found: list[Diagnostic], notes: list, semantic: bool) -> None:
        """On the loop: publish a document's diagnostics, let requests see the text
        they were found in, and ask for its lint."""
        path = source.path
        if self.open.get(path) is not source:   # closed (or closed and opened again) meanwhile
            return
        uri = self.uris[path]
        self.views[path] = view
        self.versions[uri] = version
        converted = [self.diagnostic(d, view) for d in found] + notes
        self.text_document_publish_diagnostics(types.PublishDiagnosticsParams(uri, converted, version))
        if self.linter is not None:
            self._lint_wanted[uri] = (view, view.text, domain, version, found, notes, semantic)
            asyncio.get_running_loop().create_task(self._lint_when_quiet(uri, version))

    def _errors_of(self, domain: Source) -> list[Diagnostic]:
        """A domain's errors, found once for each text it has."""
        cached = self._domain_errors.get(domain.path)
        if cached is None or cached[0] is not domain.text:
            cached = (domain.text, [d for d in domain.check() if d.severity == ERROR])
            self._domain_errors[domain.path] = cached
        return cached[1]

    def _broken_domain_message(self, domain: Source) -> str | None:
        errors = self._errors_of(domain)
        if not errors:
            return None
        name, first = Path(domain.path).name, errors[0]
        where = name if first.span is None else f"{name}:{first.span.line}:{first.span.column}"
        count = "1 error" if len(errors) == 1 else f"{len(errors)} errors, the first"
        return f"the domain {name} has {count} at {where}: {first.code} {first.name}: {first.message}"

    def _broken_domain_note(self, domain: Source, message: str) -> types.Diagnostic:
        """H104 at the top of a scenario whose domain has errors, which it would
        otherwise not show: the scenario is checked only against what of the domain
        parses, and no command accepts it until the domain is mended."""
        first = self._errors_of(domain)[0]
        related = None
        if first.span is not None:
            uri = self.uris.get(domain.path) or from_fs_path(domain.path)
            related = [types.DiagnosticRelatedInformation(
                types.Location(uri, self.positions(domain).range(first.span)), first.message)]
        top = types.Range(types.Position(0, 0), types.Position(0, 0))
        return types.Diagnostic(
            top, message + f"\nhelp: mend {Path(domain.path).name}; until then this scenario is "
            "checked against the part of it that parses, and alc refuses to compile it",
            code=RULES["domain-has-errors"].code, source="alc", severity=types.DiagnosticSeverity.Error,
            related_information=related)

    async def _lint_when_quiet(self, uri: str, version) -> None:
        await asyncio.sleep(LINT_DELAY)
        if self.versions.get(uri) == version and not self._linting:
            await self._lint_all()

    async def _lint_all(self) -> None:
        """Lint the latest text of each document asked for, one at a time; what is
        asked for meanwhile is linted next."""
        self._linting = True
        try:
            while self._lint_wanted:
                uri, (source, text, domain, version, found, notes, semantic) = self._lint_wanted.popitem()
                if self.versions.get(uri) != version:
                    continue
                domain_text, domain_path = (domain.text, domain.path) if domain else (None, None)
                try:
                    warnings = await self.linter.lint(text, source.path, domain_text, domain_path, semantic)
                except Exception:
                    logger.exception("alc.lint failed on %s", source.path)
                    continue
                if self.versions.get(uri) != version or self.views.get(source.path) is not source:
                    continue
                seen = {(d.code, d.span) for d in found}  # lint_source repeats the compiler's
                mine = str(Path(source.path))
                extra = [w for w in warnings if (w.code, w.span) not in seen
                         and (w.span is None or str(Path(w.span.path)) == mine)]
                converted = [self.diagnostic(d, source) for d in found + extra] + notes
                self.text_document_publish_diagnostics(
                    types.PublishDiagnosticsParams(uri, converted, version))
        finally:
            self._linting = False

    # --- conversions -------------------------------------------------------

    def positions(self, source: Source) -> "_Positions":
        return _Positions(source, self.workspace.position_encoding)

    def diagnostic(self, diagnostic: Diagnostic, source: Source) -> types.Diagnostic:
        """alc's diagnostic as the protocol's: code, source `alc`, severity, and the
        message with its `help:` text."""
        message = diagnostic.message + (f"\nhelp: {diagnostic.help}" if diagnostic.help else "")
        span = diagnostic.span
        where = (self.positions(source).range(span) if span is not None
                 else types.Range(types.Position(0, 0), types.Position(0, 0)))
        return types.Diagnostic(where, message, code=diagnostic.code, source="alc",
                                severity=_SEVERITY.get(diagnostic.severity,
                                                       types.DiagnosticSeverity.Information))

    def located(self, params) -> tuple[Source, int, int] | None:
        """The open document and the alc position (line, column) a request is about."""
        path = to_fs_path(params.text_document.uri) or params.text_document.uri
        source = self.views.get(path)
        if source is None:
            return None
        line, column = self.positions(source).from_client(params.position)
        return source, line, column

    def source_for(self, path: str, fallback: Source) -> Source:
        """The file at ``path``, open or on disk, to convert positions in it."""
        return self.views.get(path) or self._on_disk(path, parse=True) or fallback


def _read_regular(path: str) -> str | None:
    """A regular file's UTF-8 text, or None. O_NONBLOCK keeps the open from waiting
    should the file have become a FIFO since it was looked at; fstat checks what
    was opened."""
    try:
        descriptor = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
    except OSError:
        return None
    try:
        with os.fdopen(descriptor, "rb") as stream:
            if not stat.S_ISREG(os.fstat(stream.fileno()).st_mode):
                return None
            return stream.read().decode("utf-8-sig")   # as an editor shows it, no BOM
    except (OSError, UnicodeDecodeError):
        return None


class _Positions:
    """alc's spans (1-based, characters, end exclusive) to LSP ranges (0-based, in
    the negotiated code units) and back."""

    def __init__(self, source: Source, encoding):
        self.source = source
        self.encoding = str(encoding or types.PositionEncodingKind.Utf16)

    def _units(self, text: str) -> int:
        if self.encoding == types.PositionEncodingKind.Utf8:
            return len(text.encode("utf-8"))
        if self.encoding == types.PositionEncodingKind.Utf32:
            return len(text)
        return len(text.encode("utf-16-le")) // 2

    def position(self, line: int, column: int) -> types.Position:
        if self.source.ascii:
            return types.Position(max(line - 1, 0), max(column - 1, 0))
        text = self.source.line_text(line)
        return types.Position(max(line - 1, 0), self._units(text[:max(column - 1, 0)]))

    def range(self, span: ast.Span) -> types.Range:
        return types.Range(self.position(span.line, span.column),
                           self.position(span.end_line, span.end_column))

    def from_client(self, position: types.Position) -> tuple[int, int]:
        if self.source.ascii:
            return position.line + 1, position.character + 1
        text = self.source.line_text(position.line + 1)
        units = index = 0
        while index < len(text) and units < position.character:
            units += self._units(text[index])
            index += 1
        return position.line + 1, index + 1


def make_server(linter: Linter | None = None) -> AlcServer:
    """A server with every feature registered; ``start_io()`` runs it."""
    server = AlcServer(linter)

    @server.feature(types.SHUTDOWN)
    def shutdown(ls: AlcServer, params):
        ls._checker.shutdown(wait=False, cancel_futures=True)
        if ls.linter is not None:
            ls.linter.close()
            ls.linter = None

    @server.feature(types.TEXT_DOCUMENT_DID_OPEN)
    def did_open(ls: AlcServer, params: types.DidOpenTextDocumentParams):
        ls.refresh(params.text_document.uri)

    @server.feature(types.TEXT_DOCUMENT_DID_CHANGE)
    def did_change(ls: AlcServer, params: types.DidChangeTextDocumentParams):
        ls.refresh(params.text_document.uri)

    @server.feature(types.TEXT_DOCUMENT_DID_SAVE)
    def did_save(ls: AlcServer, params: types.DidSaveTextDocumentParams):
        path = to_fs_path(params.text_document.uri) or params.text_document.uri
        if path in ls.open:
            ls.refresh(params.text_document.uri, semantic=True)

    @server.feature(types.TEXT_DOCUMENT_DID_CLOSE)
    def did_close(ls: AlcServer, params: types.DidCloseTextDocumentParams):
        ls.close(params.text_document.uri)

    def lookup(ls: AlcServer, params):
        found = ls.located(params)
        if found is None:
            return None
        source, line, column = found
        name = features.name_at(source, line, column, source.signature)
        return (source, name) if name is not None else None

    @server.feature(types.TEXT_DOCUMENT_HOVER)
    def hover(ls: AlcServer, params: types.HoverParams):
        found = lookup(ls, params)
        if found is None:
            return None
        source, name = found
        sorts = None
        if name.kind == "variable":
            model = source.model_of(name.item, ls.domain_of(source, ls.views))
            sorts = next((dict(c.sorts) for c in _checked(model) if c.node == name.item), None)
        text = features.hover_text(name, source.signature, sorts)
        if text is None:
            return None
        return types.Hover(types.MarkupContent(types.MarkupKind.Markdown, text),
                           ls.positions(source).range(name.span))

    @server.feature(types.TEXT_DOCUMENT_DEFINITION)
    def definition(ls: AlcServer, params: types.DefinitionParams):
        found = lookup(ls, params)
        if found is None:
            return None
        source, name = found
        domain = ls.domain_of(source, ls.views)
        span = features.declaration(name, source.signature, [source] + ([domain] if domain else []))
        if span is None:
            return None
        target = source if span.path == source.path else ls.source_for(span.path, source)
        uri = ls.uris.get(span.path) or from_fs_path(span.path)
        return types.Location(uri, ls.positions(target).range(span))

    @server.feature(types.TEXT_DOCUMENT_COMPLETION)
    def completion(ls: AlcServer, params: types.CompletionParams):
        found = ls.located(params)
        if found is None:
            return None
        source, line, _ = found
        items = [types.CompletionItem(label, kind=_COMPLETION.get(kind), detail=detail)
                 for label, kind, detail in features.completions(source, line, source.signature)]
        return types.CompletionList(is_incomplete=False, items=items)

    @server.feature(types.TEXT_DOCUMENT_DOCUMENT_SYMBOL)
    def document_symbol(ls: AlcServer, params: types.DocumentSymbolParams):
        path = to_fs_path(params.text_document.uri) or params.text_document.uri
        source = ls.views.get(path)
        if source is None:
            return None
        positions = ls.positions(source)

        def convert(symbol: features.Symbol) -> types.DocumentSymbol:
            return types.DocumentSymbol(
                symbol.name or "?", _SYMBOL[symbol.kind], positions.range(symbol.span),
                positions.range(symbol.selection), detail=symbol.detail or None,
                children=[convert(c) for c in symbol.children] or None)

        return [convert(s) for s in features.symbols(source)]

    return server


def _checked(model):
    for name in ("statics", "causal_laws", "constraints", "impossibles", "denials", "cr_rules",
                 "defaults", "initial", "observations", "happenings", "goals"):
        yield from getattr(model, name)


def serve() -> None:
    """Run the language server over stdin and stdout until the client ends it."""
    # alc.lint is part of alc: imported here, so that a broken install fails at
    # start-up, loudly, rather than leave the editor without warnings, and so that
    # the lint worker forks with it imported, before any thread starts.
    import alc.lint  # noqa: F401

    linter = Linter()
    try:
        make_server(linter).start_io()
    finally:
        linter.close()
