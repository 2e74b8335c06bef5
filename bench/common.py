"""The provenance line and alc's command, for scripts not yet on bench/harness.py
(bench/bench_suite.py): the harness is where both live."""

from __future__ import annotations

from bench.harness import alc_command, describe, provenance as _provenance

__all__ = ["alc_command", "provenance"]


def provenance(*libraries) -> str:
    """``bench.harness.provenance`` as one line of text."""
    return describe(_provenance(*libraries))
