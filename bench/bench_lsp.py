"""Re-checking one edited file in `alc lsp`, on a generated domain of 10,000 laws.

    python -m bench.bench_lsp            # 10,000 laws, 9 edits of each kind
    python -m bench.bench_lsp --quick    # 1,000 laws, 3 edits of each kind

bench/gen.py writes the domain. Two measurements:

- in process, the server's check function: ``Source.update`` then ``Source.check``
  on the edited text, for each kind of edit (each edit undoes the previous one,
  so every run has a changed statement to parse and check):
    law           one law's text changes in place;
    line above    a comment line comes and goes above the laws (every law moves);
    line on top   the same on the file's first line (every declaration moves too);
    declaration   a fluent turns from basic to defined and back (the laws that
                  name it are checked again);
    sort          a sort gains and loses a parent (every law is checked again);
- over stdio, `python -m alc lsp` driven by pygls's client: the time from sending
  an incremental didChange of one law to receiving its publishDiagnostics, edits
  0.1 s apart (typing: lint, which waits for 0.3 s of quiet, does not start) and
  1 s apart (lint runs between edits, in a thread, when alc.lint is installed).

Figures are medians (and the worst). The target is 300 ms to re-check one edited
file; the ratios printed are median / target.
"""

from __future__ import annotations

import asyncio
import gc
import statistics
import sys
import tempfile
import time
from pathlib import Path

from lsprotocol import types
from pygls.lsp.client import LanguageClient

from alc.lsp import Source
from bench import harness
from bench.gen import domain

TARGET_MS = 300.0


def _toggles(text: str) -> dict[str, tuple[str, str]]:
    """For each kind of edit, the text before and after it."""
    lines = text.split("\n")
    laws = lines.index("laws")
    middle = laws + (len(lines) - laws) // 2
    edited = lines[:]
    edited[middle] = lines[middle].replace(")", ") ", 1)
    fluent = next(n for n, line in enumerate(lines) if line.startswith("  basic ") and "_lit(" in line)
    sort = next(n for n, line in enumerate(lines) if line.endswith("_item, m0_spot :: thing."))
    variants = {
        "law": (middle, edited[middle]),
        "line above": (laws + 1, "  % a comment\n" + lines[laws + 1]),
        "line on top": (0, "% a comment\n" + lines[0]),
        "declaration": (fluent, lines[fluent].replace("basic", "defined")),
        "sort": (sort, lines[sort].replace(":: thing.", ":: thing, worker.")),
    }
    out = {}
    for kind, (index, replacement) in variants.items():
        changed = lines[:]
        changed[index] = replacement
        out[kind] = (text, "\n".join(changed))
    return out


def in_process(text: str, runs: int) -> dict[str, list[float]]:
    source = Source("bench.al")
    started = time.perf_counter()
    source.update(text)
    diagnostics = source.check()
    opened = (time.perf_counter() - started) * 1000
    assert not diagnostics, diagnostics[:3]
    print(f"  open (parse and check everything): {opened:8.0f} ms")
    results = {}
    for kind, pair in _toggles(text).items():
        times = []
        for run in range(runs + 1):
            target = pair[(run + 1) % 2]
            started = time.perf_counter()
            source.update(target)
            found = source.check()
            elapsed = (time.perf_counter() - started) * 1000
            if run:  # the first edit of a kind also pays for the kind before it
                times.append(elapsed)
            assert not found or kind in ("declaration", "sort"), found[:3]
        source.update(text)
        source.check()
        results[kind] = times
    return results


async def over_stdio(path: Path, text: str, runs: int, pause: float) -> tuple[float, list[float]]:
    client = LanguageClient("bench", "0")
    published: dict[int, float] = {}

    @client.feature(types.TEXT_DOCUMENT_PUBLISH_DIAGNOSTICS)
    def on_diagnostics(params: types.PublishDiagnosticsParams):
        published.setdefault(params.version, time.perf_counter())

    async def arrival(version: int, timeout: float) -> float:
        deadline = time.perf_counter() + timeout
        while version not in published:
            if time.perf_counter() > deadline:
                raise TimeoutError(f"no diagnostics for version {version}")
            await asyncio.sleep(0.001)
        return published[version]

    await client.start_io(sys.executable, "-m", "alc", "lsp")
    try:
        await client.initialize_async(types.InitializeParams(capabilities=types.ClientCapabilities()))
        client.initialized(types.InitializedParams())
        uri = path.resolve().as_uri()
        started = time.perf_counter()
        client.text_document_did_open(types.DidOpenTextDocumentParams(
            types.TextDocumentItem(uri, "al", 1, text)))
        opened = (await arrival(1, 300) - started) * 1000
        lines = text.split("\n")
        row = lines.index("laws") + (len(lines) - lines.index("laws")) // 2
        column = lines[row].index(")")
        times = []
        for version in range(2, runs + 3):
            undo = version % 2 == 1
            end = column + 2 if undo else column + 1
            change = types.TextDocumentContentChangePartial(
                types.Range(types.Position(row, column), types.Position(row, end)), ")" if undo else ") ")
            await asyncio.sleep(pause)
            sent = time.perf_counter()
            client.text_document_did_change(types.DidChangeTextDocumentParams(
                types.VersionedTextDocumentIdentifier(version, uri), [change]))
            received = await arrival(version, 60)
            if version > 2:
                times.append((received - sent) * 1000)
        await asyncio.wait_for(client.shutdown_async(None), 60)
        client.exit(None)
        await asyncio.wait_for(client.stop(), 60)
    finally:
        if client._server is not None and client._server.returncode is None:
            client._server.kill()
            await client._server.wait()
    return opened, times


def _line(label: str, times: list[float]) -> str:
    median = statistics.median(times)
    return (f"  {label:<28} median {median:7.1f} ms   worst {max(times):7.1f} ms   "
            f"median/target {median / TARGET_MS:5.2f}")


def main(argv: list[str] | None = None) -> int:
    parser = harness.options(__doc__.splitlines()[0])
    parser.add_argument("--laws", type=int, default=None)
    args = parser.parse_args(argv)
    laws = args.laws or (1_000 if args.quick else 10_000)
    runs = args.repeat or (3 if args.quick else 9)
    limit = TARGET_MS / 1000 if laws == 10_000 else None
    target = f"re-check one edited file of 10,000 laws in under {TARGET_MS:.0f} ms"
    with harness.reporting("bench_lsp", args) as out:
        text = domain(laws)
        print(f"alc lsp: re-checking one edited file of {laws:,} laws "
              f"({len(text) / 1e6:.2f} MB, {text.count(chr(10)):,} lines); target {TARGET_MS:.0f} ms")
        print("in process (Source.update + Source.check):")
        for kind, times in in_process(text, runs).items():
            print(_line(kind, times))
            out.figure(target, f"in process, {kind} edit", statistics.median(times) / 1000, "s", limit,
                       [t / 1000 for t in times])
        gc.unfreeze()
        gc.collect()
        with tempfile.TemporaryDirectory() as folder:
            path = Path(folder) / f"generated_{laws}.al"
            path.write_text(text, encoding="utf-8")
            for pause, label in ((0.1, "typing, 0.1 s apart"), (1.0, "pausing, 1 s apart")):
                opened, times = asyncio.run(over_stdio(path, text, runs, pause))
                print(f"over stdio, didChange -> publishDiagnostics ({label}; open took {opened:.0f} ms):")
                print(_line("law", times))
                out.figure(target, f"over stdio, a law, {label}", statistics.median(times) / 1000, "s", limit,
                           [t / 1000 for t in times])
    return 0


if __name__ == "__main__":
    sys.exit(main())
