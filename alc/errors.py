"""alc's errors: one family, with a base class and one subclass per layer.

A leaf module (no imports): the runtime raises and catches these without loading
the compiler. What a user wrote wrong in an AL file is never one of these
directly: it is a ``Diagnostic``, and a stage that cannot go on raises
``CompileFailed`` (alc.diagnostics) carrying them all. The family::

    AlcError                    anything alc raises on purpose
      CompileFailed             the front end found errors (alc.diagnostics)
      Unfinished                clingo's work on a program did not come to its end
        SolveError              clingo refused the program: its messages
          ProbeError            ... lint's probe program (alc.lint.states)
        TimeLimit               the deadline came first
      NoAnswerSet               no answer set does what was asked (run these actions)
      HistoryMismatch           a plan asked for from a step where the history does not end

The other layers' errors (alc.lint.config.ConfigError, alc.guard.Refused, the
experiment's and the runtime's file errors) derive from ``AlcError`` too.
"""

from __future__ import annotations


class AlcError(Exception):
    """The base of every error alc raises on purpose; any other exception is a bug."""


class Unfinished(AlcError):
    """clingo's work on a program did not come to its end (SolveError, TimeLimit)."""


class SolveError(Unfinished):
    """clingo refused the program: its messages, with their locations."""

    def __init__(self, messages: list[str]):
        super().__init__("; ".join(messages) or "clingo failed")
        self.messages = messages

    def __reduce__(self) -> tuple[type, tuple[list[str]]]:   # to cross from lint's worker processes whole
        return type(self), (self.messages,)


class TimeLimit(Unfinished):
    """The ``deadline`` (a ``time.monotonic()`` value) came before clingo's work
    was done; the work was interrupted, and its session may not be used again."""

    def __init__(self, deadline: float):
        super().__init__("the time limit was reached")
        self.deadline = deadline

    def __reduce__(self) -> tuple[type, tuple[float]]:   # to cross from lint's worker processes whole
        return TimeLimit, (self.deadline,)


class NoAnswerSet(AlcError):
    """The program has no answer set that does what was asked: the given actions
    cannot happen from the history, or the given states contradict the domain."""


class HistoryMismatch(AlcError):
    """A plan was asked for from a step other than the one the history ends at."""
