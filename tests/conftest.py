"""Shared pytest options: `--update-golden` rewrites the golden files of
tests/test_golden.py from the current output (review the diff before committing)."""


def pytest_addoption(parser):
    parser.addoption("--update-golden", action="store_true", default=False,
                     help="rewrite tests/golden/ from the current output")
