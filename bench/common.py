"""What the benchmarks print with their figures: which alc, on what machine."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path


def provenance(*libraries) -> str:
    """The alc measured (its git commit, and whether alc/ or grammar/ had local
    changes), the Python, the given libraries' versions, cores and load."""
    import alc

    where = Path(alc.__file__).resolve().parent.parent
    try:
        commit = subprocess.run(["git", "-C", str(where), "rev-parse", "--short", "HEAD"],
                                capture_output=True, text=True, timeout=10).stdout.strip()
        dirty = subprocess.run(["git", "-C", str(where), "status", "--porcelain", "alc", "grammar"],
                               capture_output=True, text=True, timeout=10).stdout.strip()
    except OSError:
        commit, dirty = "", ""
    state = f"git {commit}{' with local changes to alc/ or grammar/' if dirty else ''}" if commit \
        else "not a git checkout"
    versions = "".join(f", {lib.__name__} {lib.__version__}" for lib in libraries)
    return (f"alc {alc.__version__} from {where} ({state}); python {sys.version.split()[0]}{versions},"
            f" nproc {os.cpu_count()}, load average {os.getloadavg()[0]:.2f}")


def alc_command() -> list[str]:
    """The command line that starts alc in a new process: the venv's `alc`
    script beside this Python, else `python -m alc`."""
    alc = Path(sys.executable).with_name("alc")
    return [str(alc)] if alc.exists() else [sys.executable, "-m", "alc"]
