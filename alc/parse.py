"""Text to AST: the Lark grammar in grammar/al.lark, a one-to-one Transformer, and
the one function that turns Lark's errors into diagnostics.

A syntax error does not stop the parse: the statement that holds it is blanked out
(newlines kept, so every later position stays true) and the file is parsed again,
so one run reports every broken statement.
"""

from __future__ import annotations

import re
from functools import lru_cache
from importlib import resources

from lark import Lark, Token, v_args
from lark.exceptions import UnexpectedCharacters, UnexpectedEOF, UnexpectedInput, UnexpectedToken
from lark.visitors import Transformer_NonRecursive

from alc import ast
from alc.diagnostics import Diagnostics

SECTION_KEYWORDS = ("sorts", "objects", "statics", "fluents", "actions", "laws",
                    "defaults", "initially", "history", "goal")
KEYWORDS = frozenset(SECTION_KEYWORDS + (
    "causes", "if", "impossible", "basic", "defined", "agent", "exogenous",
    "obs", "hpd", "true", "false", "unless", "prefer", "over",
))
MAX_SYNTAX_ERRORS = 50

_COMMENT = re.compile(r"%\*(?:.|\n)*?\*%|%[^\n]*")
_SECTION = re.compile(r"\b(?:" + "|".join(SECTION_KEYWORDS) + r")\b")
_PERIOD = re.compile(r"(?<!\.)\.(?!\.)")
_LAST_WORD = re.compile(r"(?<![A-Za-z0-9_])[a-z][A-Za-z0-9_]*\Z")


@lru_cache(maxsize=1)
def parser() -> Lark:
    grammar = resources.files("alc.grammar").joinpath("al.lark").read_text(encoding="utf-8")
    return Lark(grammar, parser="lalr", lexer="contextual", propagate_positions=True,
                maybe_placeholders=True, start=["start", "literal"])


def parse(text: str, path: str, diagnostics: Diagnostics) -> ast.Document:
    """Parse one file. Syntax errors go to ``diagnostics``; the returned document
    holds every statement that did parse."""
    masked = _COMMENT.sub(lambda m: re.sub(r"[^\n]", " ", m.group()), text)
    attempt = text
    for _ in range(MAX_SYNTAX_ERRORS):
        try:
            tree = parser().parse(attempt, start="start")
        except UnexpectedInput as error:
            offset, anchor, resume = _report(error, text, attempt, path, diagnostics)
            blanked = _blank_statement(attempt, masked, offset, anchor, resume)
            if blanked == attempt:  # no progress: stop rather than report it again
                break
            attempt = blanked
            continue
        items = _ToAst(path).transform(tree)
        return ast.Document(path, text, tuple(items))
    return ast.Document(path, text, ())


def parse_literal(text: str, path: str, diagnostics: Diagnostics) -> ast.Literal | None:
    """One literal given on the command line, such as `-is_open(d2)`."""
    try:
        tree = parser().parse(text, start="literal")
    except UnexpectedInput as error:
        _report(error, text, text, path, diagnostics)
        return None
    return _ToAst(path).transform(tree)


def _span_at(path: str, text: str, offset: int, length: int = 1) -> ast.Span:
    line = text.count("\n", 0, offset) + 1
    column = offset - (text.rfind("\n", 0, offset) + 1) + 1
    return ast.Span(path, line, column, line, column + max(1, length))


def _token_span(path: str, token: Token) -> ast.Span:
    return ast.Span(path, token.line, token.column, token.end_line, token.end_column)


def _describe(expected: set[str]) -> str:
    names = {
        "DOT": "`.`", "NAME": "a name", "VARIABLE": "a variable", "INT": "an integer",
        "LPAR": "`(`", "RPAR": "`)`", "COMMA": "`,`", "IF": "`if`", "CAUSES": "`causes`",
        "_IF": "`if`", "COLON": "`:`", "COMPARE": "a comparison", "MINUS": "`-`",
        "PLUS": "`+`", "STAR": "`*`", "EQUAL": "`=`",
    }
    words = sorted({names.get(e) or _terminal_text(e) for e in expected if e != "$END"})
    if len(words) > 6:
        return "a statement of this section"
    return ", ".join(words) if words else "the end of the file"


def _terminal_text(name: str) -> str:
    """How to show a terminal: its literal text where it has one (Lark names the
    anonymous ones ``__ANON_<n>`` in order of appearance), else its name."""
    try:
        pattern = parser().get_terminal(name).pattern
    except KeyError:
        return name
    return f"`{pattern.value}`" if pattern.type == "str" else name


def _report(error: UnexpectedInput, text: str, attempt: str, path: str,
            diagnostics: Diagnostics) -> tuple[int, int, bool]:
    """The single translation of a Lark error into a diagnostic. ``attempt`` is the
    text Lark saw (``text`` with broken statements blanked). Returns the error's
    offset, the offset of a character of the broken statement that recovery must
    blank, and whether a new statement starts at the offset (a missing period), so
    that recovery blanks only the text before it."""
    if isinstance(error, UnexpectedCharacters):
        offset = error.pos_in_stream
        if text.startswith(":-", offset) or text.startswith("<-", offset):
            diagnostics.report("neck-instead-of-if", _span_at(path, text, offset, 2),
                               "AL writes `if` between a law's head and its body",
                               help="write `if` instead of `:-`")
        else:
            char = text[offset] if offset < len(text) else ""
            diagnostics.report("unexpected-character", _span_at(path, text, offset),
                               f"unexpected character `{char}`")
        return offset, offset, False
    if isinstance(error, UnexpectedEOF) or (
            isinstance(error, UnexpectedToken) and error.token.type == "$END"):
        offset = _previous_token(attempt, len(attempt)) or 0
        expected = set(_expected(error))
        if "DOT" in expected:
            diagnostics.report("missing-period", _span_at(path, text, max(offset - 1, 0)),
                               "the last statement does not end with a period",
                               help="end every statement with `.`")
        else:
            diagnostics.report("unexpected-end", _span_at(path, text, max(offset - 1, 0)),
                               "the file ends in the middle of a statement")
        return offset, max(offset - 1, 0), False
    assert isinstance(error, UnexpectedToken)
    token = error.token
    offset = token.start_pos
    expected = set(_expected(error))
    neck = _neck(attempt, offset)
    if neck is not None:
        diagnostics.report("neck-instead-of-if", _span_at(path, text, neck, 2),
                           "AL writes `if` between a law's head and its body",
                           help=f"write `if` instead of `{text[neck:neck + 2]}`")
        return offset, offset, False
    previous = _previous_token(attempt, offset)
    if "DOT" in expected and previous is not None and text.count("\n", previous, offset) > 0:
        diagnostics.report("missing-period", _span_at(path, text, previous - 1),
                           "this statement does not end with a period",
                           help="add `.` at the end of the line")
        return offset, previous - 1, True
    keyword = _keyword_as_name(attempt, offset)
    if keyword is not None:
        start, end = keyword
        word = text[start:end]
        diagnostics.report("reserved-word", _span_at(path, text, start, end - start),
                           f"`{word}` is a keyword of AL and cannot be used as a name",
                           help=f"rename it, e.g. `{word}_`")
        return start, start, False
    if token.value in KEYWORDS and (expected & {"NAME", "VARIABLE"}):
        diagnostics.report("reserved-word", _token_span(path, token),
                           f"`{token.value}` is a keyword of AL and cannot be used as a name",
                           help=f"rename it, e.g. `{token.value}_`")
        return offset, offset, False
    if token.type == "VARIABLE" and "NAME" in expected:
        diagnostics.report("syntax-error", _token_span(path, token),
                           f"expected a name here, found the variable `{token.value}`",
                           help="names of sorts, fluents, actions and objects start with a lower-case letter")
        return offset, offset, False
    diagnostics.report("syntax-error", _token_span(path, token),
                       f"unexpected `{token.value}`; expected {_describe(expected)}")
    return offset, offset, False


def _neck(attempt: str, offset: int) -> int | None:
    """The offset of a `:-` or `<-` in the broken statement, up to the error token
    (``f :- g.`` can fail only at the `.`, once ``f :`` starts a statement)."""
    before = _COMMENT.sub(lambda m: " " * len(m.group()), attempt[:offset + 2])
    start = 0
    for match in _PERIOD.finditer(before, 0, offset):
        start = match.end()
    at = max(before.rfind(":-", start), before.rfind("<-", start))
    return at if at >= 0 else None


def _expected(error: UnexpectedInput):
    """The terminals the parser accepts at the error: Lark's ``accepts`` where it
    can tell (``expected`` also lists lookaheads of reductions that then fail)."""
    return getattr(error, "accepts", None) or getattr(error, "expected", None) or ()


def _keyword_as_name(attempt: str, offset: int) -> tuple[int, int] | None:
    """The span of the keyword just before ``offset`` if it stands where a name
    belongs: the lexer took it for a keyword, and spelled as a plain name the parse
    gets past ``offset`` (``objects goal : robot.``)."""
    before = _COMMENT.sub(lambda m: " " * len(m.group()), attempt[:offset]).rstrip()
    match = _LAST_WORD.search(before)
    if match is None or match.group() not in KEYWORDS:
        return None
    start, end = match.span()
    trial = attempt[:start] + "z" * (end - start) + attempt[end:]
    try:
        parser().parse(trial, start="start")
    except UnexpectedInput as error:
        if _error_offset(error, trial) <= offset:
            return None
    return start, end


def _error_offset(error: UnexpectedInput, text: str) -> int:
    if isinstance(error, UnexpectedToken) and error.token.type != "$END":
        return error.token.start_pos
    if isinstance(error, UnexpectedCharacters):
        return error.pos_in_stream
    return len(text)


def _previous_token(text: str, offset: int) -> int | None:
    """The end offset of the last non-blank, non-comment text before ``offset``."""
    masked = _COMMENT.sub(lambda m: " " * len(m.group()), text[:offset])
    stripped = masked.rstrip()
    return len(stripped) if stripped else None


def _blank_statement(attempt: str, masked: str, offset: int, anchor: int,
                     resume: bool) -> str:
    """Blank out the statement around ``offset``, from after the previous period
    (or section keyword) to its own period or the next section keyword, or only up
    to ``offset`` where a new statement starts there. The blanked text always holds
    ``anchor``, a character of the broken statement, so that every round makes
    progress."""
    start = 0
    for match in _PERIOD.finditer(masked, 0, offset):
        if match.end() <= anchor:
            start = match.end()
    for match in _SECTION.finditer(masked, start, offset):
        if match.end() <= anchor:
            start = max(start, match.end())
    end_match = _PERIOD.search(masked, offset)
    end = end_match.end() if end_match else len(attempt)
    section = _SECTION.search(masked, offset + 1, end)
    if section is not None:  # a section keyword after the error starts afresh
        end = section.start()
    if resume:
        end = offset
    if end <= start:
        end = min(len(attempt), start + 1)
    blank = re.sub(r"[^\n]", " ", attempt[start:end])
    return attempt[:start] + blank + attempt[end:]


@v_args(meta=True)
class _ToAst(Transformer_NonRecursive):
    """A dumb one-to-one mapping from Lark's tree onto AST nodes."""

    def __init__(self, path: str):
        super().__init__()
        self.path = path

    def _span(self, meta) -> ast.Span:
        return ast.Span(self.path, meta.line, meta.column, meta.end_line, meta.end_column)

    def _tok(self, token: Token) -> ast.Span:
        return _token_span(self.path, token)

    def start(self, meta, sections):
        return [item for section in sections for item in section]

    def _section(self, meta, items):
        return [item for item in items if not isinstance(item, Token)]

    sorts_section = objects_section = statics_section = fluents_section = _section
    actions_section = laws_section = initially_section = history_section = _section
    goal_section = defaults_section = _section

    def ident(self, meta, children):
        return ast.Ident(self._tok(children[0]), str(children[0]))

    def name_list(self, meta, children):
        return tuple(children)

    def natural(self, meta, children):
        return int(children[0])

    def negative_int(self, meta, children):
        return -int(children[0])

    def root_sorts(self, meta, children):
        return ast.SortDecl(self._span(meta), children[0], ())

    def subsorts(self, meta, children):
        return ast.SortDecl(self._span(meta), children[0], children[1])

    def range_sort(self, meta, children):
        name, low, high = children
        return ast.RangeSort(self._span(meta), name, low, high)

    def object_decl(self, meta, children):
        return ast.ObjectDecl(self._span(meta), children[0], children[1])

    def signature_decl(self, meta, children):
        name, args = children
        return ast.SignatureDecl(self._span(meta), "static", name, args or ())

    def _kinded(self, meta, children):
        kind, decl = children
        return ast.SignatureDecl(self._span(meta), str(kind), decl.name, decl.args)

    fluent_decl = action_decl = _kinded

    def causal_law(self, meta, children):
        action, head, body = children
        return ast.CausalLaw(self._span(meta), action, head, body or ())

    def state_constraint(self, meta, children):
        head, body = children
        return ast.StateConstraint(self._span(meta), head, body or ())

    def impossible(self, meta, children):
        body = children[-1]
        return ast.Impossible(self._span(meta), tuple(children[:-1]), body or ())

    def constraint(self, meta, children):
        return ast.Constraint(self._span(meta), children[-1])

    def cr_rule(self, meta, children):
        name, initially, head, body = children
        return ast.CrRule(self._span(meta), ast.Ident(self._tok(name), str(name)),
                          initially is not None, head, body or ())

    def default_rule(self, meta, children):
        name, initially, head, body, *unless = children
        return ast.Default(self._span(meta), ast.Ident(self._tok(name), str(name)),
                           initially is not None, head, body or (), tuple(unless))

    def unless(self, meta, children):
        return children[0]

    def preference(self, meta, children):
        preferred, over = children
        return ast.Preference(self._span(meta), ast.Ident(self._tok(preferred), str(preferred)),
                              ast.Ident(self._tok(over), str(over)))

    def body(self, meta, children):
        return tuple(children)

    def positive(self, meta, children):
        return ast.Literal(self._span(meta), children[0], False)

    def negative(self, meta, children):
        return ast.Literal(self._span(meta), children[0], True)

    def atom(self, meta, children):
        name, *args = children
        return ast.Atom(self._span(meta), str(name), tuple(a for a in args if a is not None))

    def comparison(self, meta, children):
        left, op, right = children
        return ast.Comparison(self._span(meta), str(op), left, right)

    def _binary(op):
        def build(self, meta, children):
            return ast.BinaryOp(self._span(meta), op, children[0], children[1])
        return build

    add = _binary("+")
    subtract = _binary("-")
    multiply = _binary("*")

    def variable(self, meta, children):
        return ast.Variable(self._tok(children[0]), str(children[0]))

    def constant(self, meta, children):
        return ast.Constant(self._tok(children[0]), str(children[0]))

    def integer(self, meta, children):
        return ast.Integer(self._tok(children[0]), int(children[0]))

    def initial_fact(self, meta, children):
        return ast.InitialFact(self._span(meta), children[0])

    def step(self, meta, children):
        return int(children[0])

    def observation(self, meta, children):
        atom, truth, step = children
        return ast.Observation(self._span(meta), atom, str(truth) == "true", step)

    def happening(self, meta, children):
        atom, step = children
        return ast.Happening(self._span(meta), atom, step)

    def goal_item(self, meta, children):
        return ast.Goal(self._span(meta), children[0])
