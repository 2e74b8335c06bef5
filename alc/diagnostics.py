"""One diagnostic type, one registry of codes, one collector and one renderer.

Every problem alc reports, from a syntax error to an unsatisfiable scenario, is a
``Diagnostic``. Codes are a letter per stage and three digits, each with a
kebab-case name; a retired code is never reused.

    S  syntax (the parser)        C  checks on names, sorts and laws
    H  scenarios and histories    P  planning and solving
    W  lint warnings              R  belief schemas, calibration and the runtime
    L  lint's configuration (pyproject.toml)
    O  writing the output files
"""

from __future__ import annotations

import difflib
import json
from dataclasses import dataclass, field
from typing import Any, Iterable, Iterator

from alc.ast import Span, source_lines
from alc.errors import AlcError

ERROR = "error"
WARNING = "warning"


@dataclass(frozen=True, slots=True)
class Rule:
    code: str
    name: str
    severity: str
    summary: str


_RULES = [
    Rule("S101", "syntax-error", ERROR, "the text does not follow the grammar"),
    Rule("S102", "missing-period", ERROR, "a statement does not end with a period"),
    Rule("S103", "neck-instead-of-if", ERROR, "`:-` written where AL uses `if`"),
    Rule("S104", "unexpected-character", ERROR, "a character that no token starts with"),
    Rule("S105", "unexpected-end", ERROR, "the file ends in the middle of a statement"),
    Rule("S106", "reserved-word", ERROR, "a keyword used as a name"),
    Rule("S107", "unreadable-file", ERROR, "a file that cannot be read as UTF-8 text"),
    Rule("S108", "forbidden-character", ERROR, "a NUL or a lone surrogate, which no program may hold"),
    Rule("C101", "undeclared-sort", ERROR, "a sort that is not declared"),
    Rule("C102", "undeclared-action", ERROR, "an action that is not declared"),
    Rule("C103", "undeclared-fluent", ERROR, "a fluent that is not declared"),
    Rule("C104", "undeclared-predicate", ERROR, "a name that is neither a fluent nor a static"),
    Rule("C105", "undeclared-constant", ERROR, "an object constant that is not declared"),
    Rule("C110", "wrong-arity", ERROR, "a name used with the wrong number of arguments"),
    Rule("C111", "wrong-sort", ERROR, "a constant of the wrong sort in an argument"),
    Rule("C112", "uninferable-variable", ERROR, "a variable whose sort cannot be inferred"),
    Rule("C113", "conflicting-variable-sorts", ERROR, "a variable used at positions of incompatible sorts"),
    Rule("C114", "arithmetic-on-symbols", ERROR, "arithmetic on a term that is not an integer"),
    Rule("C120", "causal-head-not-basic", ERROR, "the head of a causal law is not a basic fluent"),
    Rule("C121", "static-depends-on-fluent", ERROR, "a static in the head of a law whose body has fluents"),
    Rule("C122", "negated-defined-head", ERROR, "a defined fluent negated in a head"),
    Rule("C123", "misplaced-action", ERROR, "an action where a fluent or static belongs"),
    Rule("C124", "not-an-action", ERROR, "a fluent or static where an action belongs"),
    Rule("C125", "not-a-fluent", ERROR, "a static or action where a fluent belongs"),
    Rule("C130", "sort-cycle", ERROR, "a cycle in the sort hierarchy"),
    Rule("C131", "duplicate-declaration", ERROR, "a name declared twice"),
    Rule("C132", "reserved-name", ERROR, "a name that clashes with clingo or the compiler"),
    Rule("C133", "empty-range", ERROR, "an integer range sort with no values"),
    Rule("C134", "misplaced-statement", ERROR, "a scenario statement in a domain, or a declaration in a scenario"),
    Rule("C135", "non-ground", ERROR, "a variable where only constants may stand"),
    Rule("C136", "integer-out-of-range", ERROR, "an integer beyond clingo's, which are 32-bit"),
    Rule("C137", "large-range", ERROR, "an integer range sort of more than 1,000,000 values"),
    Rule("C138", "deep-term", ERROR, "an arithmetic term whose operations nest more than 100 deep"),
    Rule("C139", "integer-overflow", ERROR, "arithmetic that can leave clingo's 32-bit integers"),
    Rule("C140", "invalid-default-head", ERROR, "a default whose head is not a static or an initial basic fluent"),
    Rule("C141", "invalid-cr-head", ERROR, "a CR rule whose head is not a static or an initial basic fluent"),
    Rule("C142", "undeclared-default", ERROR, "a preference or an exception that names no default"),
    Rule("C150", "preference-cycle", ERROR, "a preference that, with the others, prefers a default over itself"),
    Rule("C151", "division-by-zero", ERROR, "a division or remainder whose divisor can only be 0"),
    Rule("C152", "functional-not-basic", ERROR, "a defined fluent declared functional"),
    Rule("C153", "misplaced-default-negation", ERROR, "`not` in a causal law or in a state constraint on a basic fluent"),
    Rule("C154", "plain-initial-default", ERROR, "a plain default about the initial state"),
    Rule("C155", "anonymous-variable-in-head", ERROR, "`_` in the head of a law, a default or a CR rule"),
    Rule("C156", "rule-parameters", ERROR, "a default or CR rule named over terms that are not its variables"),
    Rule("C157", "function-term", ERROR, "a term with a function symbol as an argument"),
    Rule("H102", "step-beyond-history", ERROR, "retired: a query past the history's current step is a projection now"),
    Rule("H103", "step-limit", ERROR, "a step beyond the 1,000 a history may run to"),
    Rule("H104", "domain-has-errors", ERROR, "a scenario whose domain has errors (the language server)"),
    Rule("H105", "step-of-static", ERROR, "a step given for a static, which has one value at every step"),
    Rule("P101", "no-goal", ERROR, "planning asked of a scenario with no goal"),
    Rule("P102", "inconsistent-history", ERROR, "the history contradicts the domain"),
    Rule("P103", "clingo-message", ERROR, "clingo refused the compiled program"),
    Rule("P104", "refused-program", ERROR, "a program holds what alc never writes, so alc does not run it"),
    Rule("L101", "invalid-configuration", ERROR, "a pyproject.toml whose [tool.alc.lint] alc cannot use"),
    Rule("O101", "unsafe-output-name", ERROR, "an output file name that is empty, `.`, `..` or holds a path separator"),
    Rule("O102", "output-not-a-file", ERROR, "a symlink, folder or other non-regular file where an output file goes"),
    Rule("O103", "unwritable-output", ERROR, "an output file that cannot be written"),
    Rule("R101", "invalid-calibration", ERROR, "a calibration file that cannot be read or has an unknown key or name"),
    Rule("R102", "probability-out-of-range", ERROR, "a calibration parameter outside its range"),
    Rule("R103", "unknown-schema-action", ERROR, "`alc schema --action` names no action of the domain"),
    Rule("R104", "invalid-artifact", ERROR, "a compiled artifact that cannot be run: malformed, tampered or of another version"),
    Rule("R105", "invalid-journal", ERROR, "a journal that cannot be resumed: malformed, ended, or of another run"),
    Rule("R106", "history-in-simulation", ERROR, "`alc run` in the simulated world of a scenario that has a history"),
    Rule("R201", "invalid-world-file", ERROR, "a world file that cannot be read, is not TOML, or uses TOML the reader refuses"),
    Rule("R202", "unknown-world-key", ERROR, "a key or table a world file does not have"),
    Rule("R203", "unknown-world-name", ERROR, "a name that is no fluent, static or action of the kind the key needs"),
    Rule("R204", "world-wrong-arity", ERROR, "an atom of a world file with the wrong number of arguments"),
    Rule("R205", "unknown-world-object", ERROR, "an object constant of a world file that the domain does not declare"),
    Rule("R206", "world-wrong-sort", ERROR, "an object of the wrong sort in an atom of a world file"),
    Rule("R207", "world-probability-out-of-range", ERROR, "a probability of a world file outside [0, 1]"),
    Rule("R208", "negative-time", ERROR, "a duration or a step of a world file below 0"),
    Rule("R209", "world-wrong-type", ERROR, "a world file value of the wrong type"),
    Rule("R210", "inconsistent-initial-state", ERROR, "a world's initial literals that the domain refuses"),
    Rule("R301", "invalid-task-file", ERROR, "a task file that cannot be read, is not TOML, or uses TOML the reader refuses"),
    Rule("R302", "unknown-task-key", ERROR, "a key or table a task file does not have"),
    Rule("R303", "task-wrong-type", ERROR, "a task file value of the wrong type"),
    Rule("R304", "task-value-out-of-range", ERROR, "a task file value outside its range, or a name the map does not have"),
]

RULES: dict[str, Rule] = {rule.name: rule for rule in _RULES}
CODES: dict[str, Rule] = {rule.code: rule for rule in _RULES}


def register(rule: Rule) -> None:
    """Add a rule from a later stage (lint); codes and names stay unique."""
    if rule.name in RULES or rule.code in CODES:
        raise ValueError(f"diagnostic {rule.code} {rule.name} registered twice")
    RULES[rule.name] = rule
    CODES[rule.code] = rule


@dataclass(frozen=True, slots=True)
class Diagnostic:
    span: Span | None
    severity: str
    code: str
    name: str
    message: str
    help: str | None = None

    def sort_key(self) -> tuple[str, int, int, str]:
        if self.span is None:
            return ("", 0, 0, self.code)
        return (self.span.path, self.span.line, self.span.column, self.code)


@dataclass
class Diagnostics:
    """The collector: every stage reports into one of these."""

    items: list[Diagnostic] = field(default_factory=list)

    def report(self, name: str, span: Span | None, message: str, help: str | None = None,
               severity: str | None = None) -> Diagnostic:
        rule = RULES[name]
        diagnostic = Diagnostic(span, severity or rule.severity, rule.code, rule.name, message, help)
        self.items.append(diagnostic)
        return diagnostic

    def extend(self, other: Iterable[Diagnostic]) -> None:
        self.items.extend(other)

    @property
    def has_errors(self) -> bool:
        return any(d.severity == ERROR for d in self.items)

    def sorted(self) -> list[Diagnostic]:
        unique = dict.fromkeys(self.items)
        return sorted(unique, key=Diagnostic.sort_key)

    def __len__(self) -> int:
        return len(self.items)

    def __iter__(self) -> Iterator[Diagnostic]:
        return iter(self.items)


class CompileFailed(AlcError):
    """Raised by a pipeline stage that cannot go on; carries what was found."""

    def __init__(self, diagnostics: Diagnostics, sources: dict[str, str] | None = None):
        super().__init__(f"{len(diagnostics)} diagnostic(s)")
        self.diagnostics = diagnostics
        self.sources = sources or {}


def suggest(name: str, candidates: Iterable[str]) -> str | None:
    """A `help:` text naming the closest declared name, if one is close."""
    matches = difflib.get_close_matches(name, sorted(set(candidates)), n=1, cutoff=0.6)
    return f"did you mean `{matches[0]}`?" if matches else None


def render(diagnostic: Diagnostic, sources: dict[str, str]) -> str:
    """`path:line:col: CODE name: message`, the source line with carets, then `help:`."""
    span = diagnostic.span
    head = f"{diagnostic.code} {diagnostic.name}: {diagnostic.message}"
    if diagnostic.severity != ERROR:
        head = f"{diagnostic.severity} {head}"
    if span is None:
        out = [f"alc: {head}"]
    else:
        out = [f"{span.path}:{span.line}:{span.column}: {head}"]
        text = sources.get(span.path)
        if text is not None:
            lines = source_lines(text)
            if 1 <= span.line <= len(lines):
                source = lines[span.line - 1]
                end = span.end_column if span.end_line == span.line else len(source) + 1
                width = max(1, end - span.column)
                gutter = str(span.line)
                pad = " " * len(gutter)
                out.append(f"{pad} |")
                out.append(f"{gutter} | {source}")
                out.append(f"{pad} | {' ' * (span.column - 1)}{'^' * width}")
    if diagnostic.help:
        out.append(f"help: {diagnostic.help}")
    return "\n".join(out)


def render_all(diagnostics: Iterable[Diagnostic], sources: dict[str, str]) -> str:
    return "\n\n".join(render(d, sources) for d in diagnostics)


def to_json(diagnostic: Diagnostic) -> dict[str, Any]:
    """The shape ruff uses: code, name, message, filename, location, end_location."""
    span = diagnostic.span
    return {
        "code": diagnostic.code,
        "name": diagnostic.name,
        "message": diagnostic.message,
        "severity": diagnostic.severity,
        "help": diagnostic.help,
        "filename": span.path if span else None,
        "location": {"row": span.line, "column": span.column} if span else None,
        "end_location": {"row": span.end_line, "column": span.end_column} if span else None,
    }


def dumps(diagnostics: Iterable[Diagnostic]) -> str:
    return json.dumps([to_json(d) for d in diagnostics], indent=2)
