"""alc's error family: one base class, the layers' errors under it, each crossing
a process boundary whole."""

import pickle
import subprocess
import sys
from pathlib import Path

import pytest

from alc import errors, runtime, solve
from alc.diagnostics import CompileFailed, Diagnostics
from alc.experiment.stats import MissingExtra
from alc.experiment.store import StoreError
from alc.experiment.tasks import TaskError
from alc.guard import Refused
from alc.lint.config import ConfigError
from alc.lint.states import ProbeError
from alc.runtime.run import JournalError
from alc.runtime.worldfile import WorldError

ROOT = Path(__file__).resolve().parents[1]


@pytest.mark.parametrize("error", [CompileFailed, ConfigError, Refused, StoreError, TaskError, MissingExtra,
                                   ProbeError, runtime.ManifestError, JournalError, WorldError,
                                   errors.SolveError, errors.TimeLimit, errors.NoAnswerSet,
                                   errors.HistoryMismatch])
def test_every_error_alc_raises_on_purpose_is_an_alc_error(error):
    assert issubclass(error, errors.AlcError)


def test_one_solve_error_for_the_solver_the_runtime_and_lint():
    assert solve.SolveError is errors.SolveError is runtime.SolveError
    assert issubclass(ProbeError, errors.SolveError) and not issubclass(errors.NoAnswerSet, errors.Unfinished)


@pytest.mark.parametrize("error", [errors.SolveError(["<block>:1:2: error: x"]), ProbeError(["a", "b"]),
                                   errors.TimeLimit(12.5)])
def test_errors_cross_from_a_worker_process_whole(error):
    copy = pickle.loads(pickle.dumps(error))
    assert type(copy) is type(error) and str(copy) == str(error)
    assert getattr(copy, "messages", None) == getattr(error, "messages", None)


def test_compile_failed_still_carries_its_diagnostics():
    diagnostics = Diagnostics()
    assert CompileFailed(diagnostics).diagnostics is diagnostics


def test_the_family_loads_nothing_else():
    script = "import sys, alc.errors\nprint(sorted(m for m in sys.modules if m.startswith('alc')))\n"
    result = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, cwd=ROOT)
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == "['alc', 'alc.errors']"
