"""Text to AST: the Lark grammar in grammar/al.lark, one-to-one callbacks that build
the AST while Lark parses, and the one function that turns Lark's errors into
diagnostics.

A syntax error does not stop the parse: the statement that holds it is blanked out
(newlines kept, so every later position stays true) and the file is parsed again,
so one run reports every broken statement.
"""

from __future__ import annotations

import gc
import hashlib
import itertools
import os
import re
import threading
from contextlib import contextmanager
from dataclasses import dataclass
from functools import lru_cache
from importlib import resources

from lark import Lark, Token
from lark import __version__ as lark_version
from lark.exceptions import UnexpectedCharacters, UnexpectedEOF, UnexpectedInput, UnexpectedToken

from alc import ast, lark_internals, tables
from alc.diagnostics import Diagnostics

SECTION_KEYWORDS = ("sorts", "objects", "statics", "fluents", "actions", "laws",
                    "defaults", "initially", "history", "goal")
KEYWORDS = frozenset(SECTION_KEYWORDS + (
    "causes", "if", "impossible", "basic", "defined", "agent", "exogenous",
    "obs", "hpd", "true", "false", "unless", "prefer", "over", "not", "plain", "except",
))
MAX_SYNTAX_ERRORS = 50

_COMMENT = ast.COMMENT
_SECTION = re.compile(r"\b(?:" + "|".join(SECTION_KEYWORDS) + r")\b")
_PERIOD = re.compile(r"(?<!\.)\.(?!\.)")
_LAST_WORD = re.compile(r"(?<![A-Za-z0-9_])[a-z][A-Za-z0-9_]*\Z")


# How alc has Lark parse grammar/al.lark; with no transformer, these give Lark's tree.
LARK_OPTIONS = {"parser": "lalr", "lexer": "contextual", "maybe_placeholders": True,
                "start": ["start", "literal"]}


def grammar() -> str:
    """The text of grammar/al.lark, for alc's parser and for the tests and benchmarks
    that want Lark's tree of it."""
    return resources.files("alc.grammar").joinpath("al.lark").read_text(encoding="utf-8")


@lru_cache(maxsize=1)
def parser() -> Lark:
    """Lark's LALR parser with ``_Builder``'s callbacks: it returns the AST, and
    builds no tree and propagates no positions on the way, which halves the time
    that a tree, ``propagate_positions`` and a Transformer over the tree took.
    Lark's analysis of the grammar is kept in a JSON file (``tables``), which a
    later process loads in a fraction of the time it takes to build."""
    path = _cache_file()
    key = _tables_key()
    lark = tables.load(path, key, _BUILDER) if path else None
    if lark is None:
        lark = Lark(grammar(), transformer=_BUILDER, **LARK_OPTIONS)
        if path:
            tables.save(lark, path, key)
    return lark


def _tables_key() -> str:
    """What the kept tables were built from: the grammar, alc's options for it,
    Lark's version, and the format of the file."""
    options = sorted((name, repr(value)) for name, value in LARK_OPTIONS.items())
    return hashlib.sha256(repr((tables.FORMAT, lark_version, options, grammar())).encode()).hexdigest()


def _cache_file() -> str | None:
    """Where the parser's tables are kept: alc's folder of the user's cache
    (``$XDG_CACHE_HOME`` if it is an absolute path, as the XDG base directory
    specification asks, else ``~/.cache``). None (no file) where the folder cannot
    be made, or where there is no home to put it in (``~`` left as it is, which
    would make a folder named `~` wherever alc runs). Whether a file there may be
    trusted is for ``tables.load`` to decide."""
    root = os.environ.get("XDG_CACHE_HOME", "")
    if not os.path.isabs(root):
        root = os.path.join(os.path.expanduser("~"), ".cache")
    if not os.path.isabs(root):
        return None
    folder = os.path.join(root, "alc")
    try:
        os.makedirs(folder, mode=0o700, exist_ok=True)
    except OSError:
        return None
    return os.path.join(folder, "parser.json")


def _run(text: str, start: str, path: str):
    """Lark's parse of ``text`` from the rule ``start``, with spans in ``path``.
    The callbacks read the path from the one ``_Builder``, so the parses whose AST
    is kept take turns (the language server may lint in a thread while it parses);
    ``_keyword_as_name`` parses only to see where an error is, and sets no path."""
    with _building(path):
        return parser().parse(text, start=start)


@contextmanager
def _building(path: str):
    """The one builder's turn, with spans in ``path``, and the collector paused."""
    with _PARSING, collector_paused():
        _BUILDER.path = path
        yield


def _run_fast(text: str, path: str) -> list | None:
    """The file's statements, parsed with tokens from ``_tokens`` instead of Lark's
    lexer, or None where that fails (a syntax error, or a Lark whose lexer
    ``_tokens`` does not know): ``parse`` then parses with Lark's own lexer, which
    reports the errors."""
    tokens = _tokens(parser())
    if tokens is None:
        return None
    with _building(path):
        try:
            return tokens(text)
        except UnexpectedInput:
            return None


# alc's own scan of the tokens, for the parser it feeds (see alc.lark_internals).
_tokens = lru_cache(maxsize=1)(lark_internals.scanner)


@contextmanager
def collector_paused():
    """The cycle collector off (then as it was): while Lark parses, which
    allocates an object or more per token and frees none of them in cycles (the
    collections the allocations set off, each young one and the old ones that
    walk every object kept so far, took about a fifth of the parse of a large
    file), and while a compile builds the model and the programs on the AST."""
    enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if enabled:
            gc.enable()


def parse(text: str, path: str, diagnostics: Diagnostics) -> ast.Document:
    """Parse one file. Syntax errors go to ``diagnostics``; the returned document
    holds every statement that did parse. Lines end where ``ast.LINE_END`` says,
    and a byte order mark at the start is skipped (``ast.lexable``)."""
    lexed = _without_forbidden(ast.lexable(text), path, diagnostics)
    items = _run_fast(lexed, path)
    if items is not None:
        return ast.Document(path, text, tuple(items))
    masked = _COMMENT.sub(lambda m: re.sub(r"[^\n]", " ", m.group()), lexed)
    attempt = lexed
    for _ in range(MAX_SYNTAX_ERRORS):
        try:
            items = _run(attempt, "start", path)
        except UnexpectedInput as error:
            offset, anchor, resume = _report(error, lexed, attempt, path, diagnostics)
            blanked = _blank_statement(attempt, masked, offset, anchor, resume)
            if blanked == attempt:  # no progress: stop rather than report it again
                break
            attempt = blanked
            continue
        return ast.Document(path, text, tuple(items))
    return ast.Document(path, text, ())


_FORBIDDEN = re.compile("[\x00\ud800-\udfff]")


def _without_forbidden(text: str, path: str, diagnostics: Diagnostics) -> str:
    """``text`` with each character that no program may hold reported (S108) and
    blanked, so that the parse goes on: a NUL, since clingo reads a program as a C
    string, to its first NUL (a NUL in a comment that the quote of a statement
    carries into the program cut the program short there), and a lone surrogate,
    which is no character of Unicode text and cannot be written as UTF-8 (an
    editor may send one; a file read as UTF-8 holds none)."""
    if "\x00" not in text and text.isascii():
        return text
    found = list(itertools.islice(_FORBIDDEN.finditer(text), MAX_SYNTAX_ERRORS))
    for match in found:
        char = match.group()
        what = "a NUL character" if char == "\x00" else f"the lone surrogate U+{ord(char):04X}"
        diagnostics.report("forbidden-character", ast.span_at(path, text, match.start()),
                           f"{what}, which no AL file may hold",
                           help="delete it: clingo, which alc compiles to, cannot read it")
    return _FORBIDDEN.sub(" ", text) if found else text


def parse_literal(text: str, path: str, diagnostics: Diagnostics) -> ast.Literal | None:
    """One literal given on the command line, such as `-is_open(d2)`."""
    try:
        return _run(text, "literal", path)
    except UnexpectedInput as error:
        _report(error, text, text, path, diagnostics)
        return None


def _token_span(path: str, token: Token) -> ast.Span:
    return ast.Span(path, token.line, token.column, token.end_line, token.end_column)


def _describe(expected: set[str]) -> str:
    names = {
        "DOT": "`.`", "NAME": "a name", "VARIABLE": "a variable", "ANONYMOUS": "a variable", "INT": "an integer",
        "LPAR": "`(`", "RPAR": "`)`", "COMMA": "`,`", "IF": "`if`", "CAUSES": "`causes`",
        "_IF": "`if`", "COLON": "`:`", "COMPARE": "a comparison", "MINUS": "`-`",
        "PLUS": "`+`", "STAR": "`*`", "EQUAL": "`=`",
    }
    words = sorted({names.get(e) or _terminal_text(e) for e in expected if e != "$END"})
    # Seven: what may start a condition (`(`, `-`, `not`, `|`, a name, a variable,
    # an integer) is still listed; more is a statement's start, said as such.
    if len(words) > 7:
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
            diagnostics.report("neck-instead-of-if", ast.span_at(path, text, offset, 2),
                               "AL writes `if` between a law's head and its body",
                               help="write `if` instead of `:-`")
        else:
            char = text[offset] if offset < len(text) else ""
            diagnostics.report("unexpected-character", ast.span_at(path, text, offset),
                               f"unexpected character `{char}`")
        return offset, offset, False
    if isinstance(error, UnexpectedEOF) or (
            isinstance(error, UnexpectedToken) and error.token.type == "$END"):
        offset = _previous_token(attempt, len(attempt)) or 0
        expected = set(_expected(error))
        if "DOT" in expected:
            diagnostics.report("missing-period", ast.span_at(path, text, max(offset - 1, 0)),
                               "the last statement does not end with a period",
                               help="end every statement with `.`")
        else:
            diagnostics.report("unexpected-end", ast.span_at(path, text, max(offset - 1, 0)),
                               "the file ends in the middle of a statement")
        return offset, max(offset - 1, 0), False
    assert isinstance(error, UnexpectedToken)
    token = error.token
    offset = token.start_pos
    expected = set(_expected(error))
    neck = _neck(attempt, offset)
    if neck is not None:
        diagnostics.report("neck-instead-of-if", ast.span_at(path, text, neck, 2),
                           "AL writes `if` between a law's head and its body",
                           help=f"write `if` instead of `{text[neck:neck + 2]}`")
        # Recovery blanks the statement from the `:-` on: left in place, it would
        # be reported again at the next error after it.
        return offset, neck, False
    previous = _previous_token(attempt, offset)
    if "DOT" in expected and previous is not None and text.count("\n", previous, offset) > 0:
        diagnostics.report("missing-period", ast.span_at(path, text, previous - 1),
                           "this statement does not end with a period",
                           help="add `.` at the end of the line")
        return offset, previous - 1, True
    keyword = _keyword_as_name(attempt, offset)
    if keyword is not None:
        start, end = keyword
        word = text[start:end]
        diagnostics.report("reserved-word", ast.span_at(path, text, start, end - start),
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


def _number(digits: str) -> int:
    """The integer the digits write; beyond any that clingo's 32 bits hold, one
    beyond them (2**40), which the checks report (C136): Python refuses to read
    more than 4,300 digits."""
    return int(digits) if len(digits.lstrip("0")) <= 12 else 2 ** 40


@dataclass(frozen=True, slots=True)
class _Parenthesized:
    """A term in parentheses, as the rule around it gets it: the term's own span
    leaves the parentheses out, the span of an operation or comparison on it takes
    them in."""

    term: ast.Term
    open: Token
    close: Token


def _term(child) -> ast.Term:
    return child.term if isinstance(child, _Parenthesized) else child


def _start(child) -> tuple[int, int]:
    """Where a child of a rule starts: a token, a node or a term in parentheses."""
    if isinstance(child, Token):
        return child.line, child.column
    if isinstance(child, _Parenthesized):
        return child.open.line, child.open.column
    return child.span.line, child.span.column


def _end(child) -> tuple[int, int]:
    if isinstance(child, Token):
        return child.end_line, child.end_column
    if isinstance(child, _Parenthesized):
        return child.close.end_line, child.close.end_column
    return child.span.end_line, child.span.end_column


class _Builder:
    """Lark's callbacks, one per rule or alias of grammar/al.lark: the LALR parser
    calls each as it reduces, with the children Lark keeps (tokens, nodes built
    before, None for a missing optional part), so the AST is built with no tree in
    between. A node's span runs from the start of its first token to the end of its
    last, parentheses and periods included, as Lark's propagate_positions gave it.

    Lark binds these methods once, when it builds the parser, so ``path``, the file
    that spans name, is set before each parse (see ``_run``). No method bears the
    name of a rule that Lark inlines (`_section`, `_condition`): Lark builds its own
    small tree for those, to splice into the parent."""

    path = ""

    def _span(self, first, last) -> ast.Span:
        return ast.Span(self.path, *_start(first), *_end(last))

    def _tok(self, token: Token) -> ast.Span:
        return _token_span(self.path, token)

    def start(self, sections):
        return [item for section in sections for item in section]

    def _statements(self, children):
        """A section's statements, without the keyword `initially` (a named
        terminal, kept because it also marks defaults)."""
        return [child for child in children if not isinstance(child, Token)]

    sorts_section = objects_section = statics_section = fluents_section = _statements
    actions_section = laws_section = initially_section = history_section = _statements
    goal_section = defaults_section = _statements

    def ident(self, children):
        token = children[0]
        return ast.Ident(self._tok(token), str(token))

    def name_list(self, children):
        return tuple(children)

    def natural(self, children):
        return _number(children[0])

    def negative_int(self, children):
        return -_number(children[0])

    def root_sorts(self, children):
        names, dot = children
        return ast.SortDecl(self._span(names[0], dot), names, ())

    def subsorts(self, children):
        names, parents, dot = children
        return ast.SortDecl(self._span(names[0], dot), names, parents)

    def range_sort(self, children):
        name, low, high, dot = children
        return ast.RangeSort(self._span(name, dot), name, low, high)

    def range_subsort(self, children):
        name, low, high, parents, dot = children
        return ast.RangeSort(self._span(name, dot), name, low, high, parents)

    def object_decl(self, children):
        names, sort, dot = children
        return ast.ObjectDecl(self._span(names[0], dot), names, sort)

    def signature_decl(self, children):
        name, args, dot = children
        return ast.SignatureDecl(self._span(name, dot), "static", name, args or ())

    def _kinded(self, children):
        kind, decl = children
        return ast.SignatureDecl(self._span(kind, decl), str(kind), decl.name, decl.args)

    fluent_decl = action_decl = _kinded

    def functional_decl(self, children):
        name, args, value, dot = children
        return ast.SignatureDecl(self._span(name, dot), "static", name, args or (), value)

    def functional_fluent(self, children):
        kind, decl = children
        return ast.SignatureDecl(self._span(kind, decl), str(kind), decl.name, decl.args, decl.value)

    def causal_law(self, children):
        action, head, body, dot = children
        return ast.CausalLaw(self._span(action, dot), action, head, body or ())

    def state_constraint(self, children):
        head, body, dot = children
        return ast.StateConstraint(self._span(head, dot), head, body or ())

    def impossible(self, children):
        keyword, *actions, body, dot = children
        return ast.Impossible(self._span(keyword, dot), tuple(actions), body or ())

    def constraint(self, children):
        keyword, body, dot = children
        return ast.Constraint(self._span(keyword, dot), body)

    def rule_name(self, children):
        return children[0]

    def _rule_ident(self, atom: ast.Atom) -> ast.Ident:
        """The name of a rule written `d(X, Y)`: the name alone, its span its own."""
        s = atom.span
        return ast.Ident(ast.Span(s.path, s.line, s.column, s.line, s.column + len(atom.name)), atom.name)

    def cr_rule(self, children):
        name, initially, head, body, dot = children
        return ast.CrRule(self._span(name, dot), self._rule_ident(name),
                          initially is not None, head, body or (), name.args)

    def default_rule(self, children):
        name, initially, head, body, *unless, dot = children
        return ast.Default(self._span(name, dot), self._rule_ident(name),
                           initially is not None, head, body or (), tuple(unless), params=name.args)

    def plain_default(self, children):
        keyword, name, initially, head, body, *unless, dot = children
        return ast.Default(self._span(keyword, dot), self._rule_ident(name),
                           initially is not None, head, body or (), tuple(unless), plain=True,
                           params=name.args)

    def exception(self, children):
        keyword, instance, body, dot = children
        return ast.DefaultException(self._span(keyword, dot), instance, body or ())

    def unless(self, children):
        return children[0]

    def preference(self, children):
        keyword, preferred, over, dot = children
        return ast.Preference(self._span(keyword, dot),
                              ast.Ident(self._tok(preferred), str(preferred)),
                              ast.Ident(self._tok(over), str(over)))

    def body(self, children):
        return tuple(children)

    def positive(self, children):
        atom = children[0]
        return ast.Literal(atom.span, atom, False)

    def negative(self, children):
        minus, atom = children
        return ast.Literal(self._span(minus, atom), atom, True)

    def naf(self, children):
        keyword, literal = children
        return ast.Naf(self._span(keyword, literal), literal)

    def atom(self, children):
        """``name`` with no arguments comes with two placeholders for the missing
        ``(args)``, else the last child is the closing parenthesis."""
        name, *args, close = children
        if close is None:
            return ast.Atom(self._tok(name), str(name), ())
        return ast.Atom(self._span(name, close), str(name), tuple(_term(a) for a in args))

    def comparison(self, children):
        left, op, right = children
        return ast.Comparison(self._span(left, right), str(op), _term(left), _term(right))

    def _binary(op):
        def build(self, children):
            left, right = children
            return ast.BinaryOp(self._span(left, right), op, _term(left), _term(right))
        return build

    add = _binary("+")
    subtract = _binary("-")
    multiply = _binary("*")
    divide = _binary("/")
    modulo = _binary("\\")

    def absolute(self, children):
        open_, inner, close = children
        return ast.Absolute(self._span(open_, close), _term(inner))

    def primary(self, children):
        """Only `( sum )` reaches here; Lark passes a lone primary on as it is."""
        open_, inner, close = children
        return _Parenthesized(_term(inner), open_, close)

    def variable(self, children):
        token = children[0]
        return ast.Variable(self._tok(token), str(token))

    def function_term(self, children):
        name, *args, close = children
        return ast.FunctionTerm(self._span(name, close), str(name), tuple(_term(a) for a in args))

    def anonymous(self, children):
        token = children[0]
        return ast.Variable(self._tok(token), ast.ANONYMOUS)

    def constant(self, children):
        token = children[0]
        return ast.Constant(self._tok(token), str(token))

    def integer(self, children):
        token = children[0]
        return ast.Integer(self._tok(token), _number(token))

    def initial_fact(self, children):
        literal, dot = children
        return ast.InitialFact(self._span(literal, dot), literal)

    def step(self, children):
        return _number(children[0])

    def observation(self, children):
        keyword, atom, truth, step, dot = children
        return ast.Observation(self._span(keyword, dot), atom, str(truth) == "true", step)

    def happening(self, children):
        keyword, atom, step, dot = children
        return ast.Happening(self._span(keyword, dot), atom, step)

    def goal_item(self, children):
        body, dot = children
        return ast.Goal(self._span(body[0], dot), body)


_BUILDER = _Builder()
_PARSING = threading.Lock()
