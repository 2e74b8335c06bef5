"""Every use alc makes of Lark's private internals, in one place.

Two things alc does need more of Lark than its public API gives:

- ``scanner``: alc's own scan of the tokens, fed to Lark's LALR parser. It reads
  the contextual lexer's per-state lexers (``parser.lexer.lexers``), each one's
  compiled expression (``scanner._mres``), keyword callbacks (``UnlessCallback``)
  and ignored and newline terminals, and makes ``Token``s by hand. On 10,000
  laws it parses in 1.25 s of CPU where Lark's own lexer takes 1.65 s (median of
  5, interleaved, on a loaded machine).
- ``tables`` and ``load_tables``: Lark's analysis of the grammar as plain data
  (``memo_serialize``, less the options in ``lark.lark._LOAD_ALLOWED_OPTIONS``)
  and back (``Lark._load_from_dict``), for alc.tables to keep as JSON.

Each degrades rather than breaks when Lark changes (the scan gives None and the
parse uses Lark's lexer; the tables are rebuilt), so nothing here could fail
quietly and go unnoticed but for ``missing``, which names what is gone and which
tests/test_lark_internals.py asserts is empty. pyproject.toml bounds Lark below
its next major version.
"""

from __future__ import annotations

from typing import Any, Callable

from lark import Lark, Token
from lark.grammar import Rule
from lark.lexer import TerminalDef

TOKEN_SLOTS = frozenset({"type", "start_pos", "value", "line", "column", "end_line", "end_column", "end_pos"})


def scanner(lark: Lark) -> Callable[[str], list[Any] | None] | None:
    """A function that parses a text from ``start`` as ``lark``'s contextual lexer
    and LALR parser do, with the lexing done here: Lark matched each token, and made
    it, in Python, and that was half the parse of a large file. The lexer of the
    parser's state (Lark's own, one for each set of terminals a state accepts)
    matches at the current position with its one regular expression, and a name
    that spells a keyword of that lexer becomes the keyword, as in Lark; the
    positions are counted as Lark counts them.

    The lexers are those of ``lark``, whose parse table numbers the states they
    are kept by, and the tokens go to the same ``lark``: two builds of the parser
    (a new process, or one loaded from the kept tables) may number the states
    differently.

    None where this Lark is not built as this expects: ``alc.parse`` then always
    uses Lark's lexer (correct, and slower: ``missing`` says what changed)."""
    try:
        from lark.lexer import UnlessCallback
        lexers = lark.parser.lexer.lexers
    except (ImportError, AttributeError):
        return None
    if set(Token.__slots__) != TOKEN_SLOTS:
        return None
    by_state: dict[int, tuple[Any, ...]] = {}

    def lexer(state: int) -> tuple[Any, ...] | None:
        """The state's expression, its keywords by the terminal they are spelled
        in, and the terminals it ignores and that may hold a newline."""
        try:
            basic = lexers[state]
            (expression,) = basic.scanner._mres
            callbacks = basic.callback
            keywords = {kind: {t.pattern.value: t.name for t in callback.scanner.terminals}
                        for kind, callback in callbacks.items() if type(callback) is UnlessCallback}
            if len(keywords) != len(callbacks) or set(callbacks) & basic.ignore_types:
                return None
            found = (expression.match, keywords, basic.ignore_types, basic.newline_types)
        except (AttributeError, KeyError, TypeError, ValueError):
            return None
        by_state[state] = found
        return found

    new = str.__new__

    def run(text: str) -> list[Any] | None:
        interactive = lark.parse_interactive(text, start="start")
        feed, states = interactive.parser_state.feed_token, interactive.parser_state.state_stack
        line, line_start, position, end, token = 1, 0, 0, len(text), None
        while position < end:
            found = by_state.get(states[-1]) or lexer(states[-1])
            if found is None:
                return None
            match, keywords, ignored, newlines = found
            matched = match(text, position)
            if matched is None:
                return None   # Lark's lexer raises here
            start, value, kind = position, matched.group(), matched.lastgroup
            position = matched.end()
            first_line, column = line, start - line_start + 1
            if kind in newlines and "\n" in value:
                line += value.count("\n")
                line_start = start + value.rindex("\n") + 1
            if kind in ignored:
                continue
            token = new(Token, value)
            token.type = keywords[kind].get(value, kind) if kind in keywords else kind
            token.start_pos, token.value, token.end_pos = start, value, position
            token.line, token.column = first_line, column
            token.end_line, token.end_column = line, position - line_start + 1
            feed(token)
        return interactive.feed_eof(token)  # type: ignore[no-untyped-call, no-any-return]

    return run



def tables(lark: Lark) -> tuple[dict[str, Any], dict[int, Any]]:
    """Lark's tables of ``lark`` as plain data (dicts, lists, tuples, strings,
    numbers) and their memo, without the options every load gives again."""
    from lark.lark import _LOAD_ALLOWED_OPTIONS

    data, memo = lark.memo_serialize([TerminalDef, Rule])
    data["options"] = {name: value for name, value in data["options"].items()
                       if name not in _LOAD_ALLOWED_OPTIONS}
    return data, memo


def load_tables(data: dict[str, Any], memo: dict[int, Any], transformer: Any) -> Lark:
    """The parser from ``tables``' data, with ``transformer``'s callbacks."""
    return Lark._load_from_dict(data, memo, transformer=transformer)  # type: ignore[no-untyped-call, no-any-return]


def missing(lark: Lark) -> list[str]:
    """What of Lark's internals that alc reads is not there (or not as alc reads
    it) in this Lark: empty where everything here works as written."""
    gone = []
    try:
        from lark.lexer import UnlessCallback  # noqa: F401
    except ImportError:
        gone.append("lark.lexer.UnlessCallback")
    try:
        from lark.lark import _LOAD_ALLOWED_OPTIONS  # noqa: F401
    except ImportError:
        gone.append("lark.lark._LOAD_ALLOWED_OPTIONS")
    if not callable(getattr(Lark, "_load_from_dict", None)):
        gone.append("Lark._load_from_dict")
    if set(getattr(Token, "__slots__", ())) != TOKEN_SLOTS:
        gone.append(f"Token.__slots__ as {sorted(TOKEN_SLOTS)}")
    lexers = getattr(getattr(getattr(lark, "parser", None), "lexer", None), "lexers", None)
    if not isinstance(lexers, dict) or not lexers:
        gone.append("Lark.parser.lexer.lexers (the contextual lexer's lexer of each state)")
    else:
        if not all(hasattr(getattr(lexer, "scanner", None), "_mres") for lexer in lexers.values()):
            gone.append("scanner._mres of a state's lexer")
        for name in ("callback", "ignore_types", "newline_types"):
            if not all(hasattr(lexer, name) for lexer in lexers.values()):
                gone.append(f"{name} of a state's lexer")
    state = lark.parse_interactive("", start="start").parser_state
    for name in ("feed_token", "state_stack"):
        if not hasattr(state, name):
            gone.append(f"ParserState.{name}")
    if scanner(lark) is None:
        gone.append("scanner(lark): the lexers are not as alc's scan reads them")
    return gone
