"""Ending the `alc` command on Ctrl-C, and at the end of its `--time-limit`.

clingo 5 cannot interrupt grounding, and while it grounds or solves the main
thread runs no Python code, so a Python signal handler would run only after
clingo's call returns (7 s and 94 s after the signal were measured). clingo's
Python API releases the GIL inside its calls, though: in the process `alc` runs
(``main``), a watcher thread waits on the descriptor Python's C-level handler
writes each signal's number to (``signal.set_wakeup_fd``), and on SIGINT ends
the process at once, with one line and exit code INTERRUPTED, no traceback.

The commands raise ``alc.solve.TimeLimit`` at their deadline themselves (exit
code TIME_LIMIT); as one ground call may run past it, the same thread ends the
process GRACE seconds after the deadline if the command has not ended by then.

Either way the process ends with ``os._exit`` (as ``alc.cli`` ends every
command), once the output written so far is flushed, and the worker processes
lint started are killed first. Nothing here runs in a process that only imports
alc (a test, the language server, a robot): ``main`` alone starts the watcher.
"""

from __future__ import annotations

import os
import select
import signal
import sys
import threading
import time

INTERRUPTED, TIME_LIMIT = 130, 3
GRACE = 0.5
WATCHER = "alc-stop"
TIME_LIMIT_MESSAGE = "alc: the time limit was reached (--time-limit)"

_arming: int | None = None          # written to when a deadline is armed
_hard_stop: float | None = None     # time.monotonic() at which the watcher ends the process


def main() -> None:
    """The `alc` command: Ctrl-C is heard from before alc.cli is imported (a
    Ctrl-C while Python imports typer and Lark printed a traceback). `alc --help`
    is answered without typer (alc/usage.py)."""
    watch()
    from alc import usage

    if usage.answers(sys.argv[1:]):
        usage.show()
    from alc.cli import main as run

    run()


def watch() -> None:
    """Start the watcher thread (from the main thread, once)."""
    global _arming
    if _arming is not None:
        return
    signals_read, signals_write = os.pipe()
    arming_read, _arming = os.pipe()
    for fd in (signals_read, signals_write):
        os.set_blocking(fd, False)
    signal.set_wakeup_fd(signals_write, warn_on_full_buffer=False)
    # The main thread must not raise KeyboardInterrupt as well: the watcher ends
    # the process, and a traceback could be printed meanwhile.
    signal.signal(signal.SIGINT, lambda number, frame: None)
    threading.Thread(target=_watch, args=(signals_read, arming_read), name=WATCHER, daemon=True).start()


def arm(deadline: float) -> None:
    """End the process GRACE seconds after ``deadline`` (a ``time.monotonic()``
    value) if it is still running; nothing without the watcher."""
    global _hard_stop
    if _arming is None:
        return
    _hard_stop = deadline + GRACE
    os.write(_arming, b"x")


def alone() -> bool:
    """Whether the process runs no thread but this one and the watcher, which
    holds no lock while it waits (lint forks workers only then)."""
    current = threading.current_thread()
    return all(t is current or t.name == WATCHER for t in threading.enumerate())


def _watch(signals: int, arming: int) -> None:
    while True:
        stop = _hard_stop
        timeout = None if stop is None else max(0.0, stop - time.monotonic())
        ready, _, _ = select.select([signals, arming], [], [], timeout)
        if signals in ready:
            try:
                received = os.read(signals, 512)
            except BlockingIOError:
                received = b""
            if signal.SIGINT in received:
                _end("alc: interrupted", INTERRUPTED)
        elif arming in ready:
            os.read(arming, 512)
        elif stop is not None and time.monotonic() >= stop:
            _end(TIME_LIMIT_MESSAGE, TIME_LIMIT)


def _end(message: str, code: int) -> None:
    import multiprocessing

    for child in multiprocessing.active_children():
        child.kill()
    try:
        if sys.stdout is not None:
            sys.stdout.flush()
    except (OSError, ValueError):
        pass
    try:
        # Not through sys.stderr: the main thread may hold its lock.
        os.write(2, (message + "\n").encode())
    except OSError:
        pass
    os._exit(code)
