"""Property tests of alc.parse.parse: whatever the text, it returns a Document and
diagnostics with sane spans and known codes; valid programs parse without any."""

from __future__ import annotations

import re
import string
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from lark.exceptions import UnexpectedInput

from alc import ast
from alc.diagnostics import CODES, Diagnostics
from alc.parse import KEYWORDS, MAX_SYNTAX_ERRORS, _run, _run_fast, parse

PATH = "prop.al"
ROOT = Path(__file__).resolve().parent.parent
SETTINGS = settings(max_examples=200, deadline=None,
                    suppress_health_check=[HealthCheck.too_slow])

PUNCTUATION = [".", ",", ":", "::", "(", ")", "=", "..", "-", "+", "*", "!=", "<=",
               ">=", "<", ">", ":-", "<-", ":+", "%", "%*", "*%", "\n"]
TOKENS = sorted(KEYWORDS) + PUNCTUATION + ["a", "f", "g", "robot", "X", "Y", "0", "3", " "]
ALPHABET = string.printable + "".join(sorted(set("".join(PUNCTUATION))))


def run(text: str) -> tuple[ast.Document, Diagnostics]:
    diagnostics = Diagnostics()
    document = parse(text, PATH, diagnostics)
    return document, diagnostics


def check_result(text: str, document, diagnostics: Diagnostics) -> None:
    """All that parse() may give back: a Document of this text, and syntax
    diagnostics whose spans lie inside the text."""
    assert isinstance(document, ast.Document)
    assert document.path == PATH
    assert document.text == text
    assert isinstance(document.items, tuple)
    lines = ast.LINE_END.split(text)   # \n, \r\n or a lone \r, as the parser counts lines
    assert len(diagnostics) <= MAX_SYNTAX_ERRORS
    seen = set()
    for diagnostic in diagnostics:
        assert diagnostic.code in CODES
        assert diagnostic.code.startswith("S")
        assert CODES[diagnostic.code].name == diagnostic.name
        for internal in ("__ANON", "_IF"):  # Lark's names for terminals stay inside
            assert internal not in diagnostic.message or internal in text
        span = diagnostic.span
        assert span is not None and span.path == PATH
        assert 1 <= span.line <= len(lines) + 1
        assert span.column >= 1
        if span.line <= len(lines):
            assert span.column <= len(lines[span.line - 1]) + 1
        assert (span.end_line, span.end_column) > (span.line, span.column)
        key = (diagnostic.code, span)
        assert key not in seen, f"{diagnostic.code} reported twice at {span}"
        seen.add(key)
    for item in document.items:
        assert 1 <= item.span.line <= item.span.end_line <= len(lines)


# --- (a) random text -----------------------------------------------------------

token_soup = st.lists(
    st.one_of(st.sampled_from(TOKENS), st.text(alphabet=ALPHABET, max_size=3)),
    max_size=40,
).flatmap(lambda parts: st.lists(st.sampled_from([" ", "", "\n"]),
                                 min_size=len(parts), max_size=len(parts))
          .map(lambda seps: "".join(p + s for p, s in zip(parts, seps))))


@SETTINGS
@given(st.text(alphabet=ALPHABET, max_size=200))
def test_random_characters_never_crash(text):
    check_result(text, *run(text))


@SETTINGS
@given(st.one_of(st.sampled_from(list(KEYWORDS)).map(lambda k: k + " "), st.just(""))
       .flatmap(lambda head: token_soup.map(lambda body: head + body)))
def test_random_tokens_never_crash(text):
    check_result(text, *run(text))


# --- (b) valid programs and their mutations ------------------------------------

names = st.from_regex(r"[a-z][a-z0-9_]{0,5}", fullmatch=True).filter(
    lambda n: n not in KEYWORDS)
variables = st.from_regex(r"[A-Z][A-Za-z0-9_]{0,3}", fullmatch=True)
integers = st.integers(0, 99).map(str)

terms = st.recursive(
    st.one_of(names, variables, integers),
    lambda inner: st.tuples(inner, st.sampled_from(["+", "-", "*"]), inner).map(
        lambda t: f"({t[0]}){t[1]}({t[2]})" if t[1] == "*" else f"{t[0]} {t[1]} ({t[2]})"),
    max_leaves=4,
)


def comma(items: list[str]) -> str:
    return ", ".join(items)


atoms = st.tuples(names, st.lists(terms, max_size=3)).map(
    lambda t: f"{t[0]}({comma(t[1])})" if t[1] else t[0])
literals = st.tuples(st.booleans(), atoms).map(lambda t: ("-" if t[0] else "") + t[1])
comparisons = st.tuples(terms, st.sampled_from(["!=", "<=", ">=", "=", "<", ">"]), terms).map(
    lambda t: f"{t[0]} {t[1]} {t[2]}")
conditions = st.one_of(literals, comparisons)
bodies = st.lists(conditions, min_size=1, max_size=3).map(comma)
optional_body = st.one_of(st.just(""), bodies.map(lambda b: f" if {b}"))
name_lists = st.lists(names, min_size=1, max_size=3).map(comma)
signatures = st.tuples(names, st.lists(names, max_size=3)).map(
    lambda t: f"{t[0]}({comma(t[1])})" if t[1] else t[0])

STATEMENTS = {
    "sorts": st.one_of(
        name_lists.map(lambda n: f"{n}."),
        st.tuples(name_lists, name_lists).map(lambda t: f"{t[0]} :: {t[1]}."),
        st.tuples(names, st.integers(-9, 9), st.integers(-9, 9)).map(
            lambda t: f"{t[0]} = {t[1]}..{t[2]}."),
    ),
    "objects": st.tuples(name_lists, names).map(lambda t: f"{t[0]} : {t[1]}."),
    "statics": signatures.map(lambda s: f"{s}."),
    "fluents": st.tuples(st.sampled_from(["basic", "defined"]), signatures).map(
        lambda t: f"{t[0]} {t[1]}."),
    "actions": st.tuples(st.sampled_from(["agent", "exogenous"]), signatures).map(
        lambda t: f"{t[0]} {t[1]}."),
    "laws": st.one_of(
        st.tuples(atoms, literals, optional_body).map(lambda t: f"{t[0]} causes {t[1]}{t[2]}."),
        st.tuples(literals, optional_body).map(lambda t: f"{t[0]}{t[1]}."),
        st.tuples(st.lists(atoms, min_size=1, max_size=2), optional_body).map(
            lambda t: f"impossible {comma(t[0])}{t[1]}."),
    ),
    "initially": literals.map(lambda l: f"{l}."),
    "history": st.one_of(
        st.tuples(atoms, st.sampled_from(["true", "false"]), st.integers(0, 20)).map(
            lambda t: f"obs({t[0]}, {t[1]}, {t[2]})."),
        st.tuples(atoms, st.integers(0, 20)).map(lambda t: f"hpd({t[0]}, {t[1]})."),
    ),
    "goal": bodies.map(lambda b: f"{b}."),
}

separators = st.sampled_from([" ", "\n", "  ", "\n\n", " % a line comment\n",
                              "\n%* a block\ncomment *%\n", "\t"])
sections = st.sampled_from(sorted(STATEMENTS)).flatmap(
    lambda keyword: st.lists(STATEMENTS[keyword], max_size=3).map(
        lambda statements: (keyword, statements)))


@st.composite
def programs(draw) -> tuple[str, int]:
    """A valid AL text and the number of statements in it."""
    parts, count = [], 0
    for keyword, statements in draw(st.lists(sections, max_size=5)):
        parts += [keyword, draw(separators)]
        for statement in statements:
            parts += [statement, draw(separators)]
        count += len(statements)
    return "".join(parts), count


@SETTINGS
@given(programs())
def test_valid_programs_parse_cleanly(program):
    text, count = program
    document, diagnostics = run(text)
    check_result(text, document, diagnostics)
    assert [d.code for d in diagnostics] == []
    assert len(document.items) == count


TOKEN = re.compile(r"::|\.\.|!=|<=|>=|:-|[A-Za-z0-9_]+|\S|\s+")


@st.composite
def mutated_programs(draw) -> str:
    text, _ = draw(programs())
    for _ in range(draw(st.integers(1, 3))):
        kind = draw(st.sampled_from(["delete", "insert", "replace",
                                     "delete-token", "insert-token", "replace-token"]))
        if kind.endswith("token"):
            tokens = TOKEN.findall(text)
            at = draw(st.integers(0, len(tokens)))
            new = draw(st.sampled_from(TOKENS))
            if kind == "insert-token":
                tokens.insert(at, new)
            elif at < len(tokens):
                tokens[at:at + 1] = [] if kind == "delete-token" else [new]
            text = "".join(tokens)
        else:
            at = draw(st.integers(0, len(text)))
            new = draw(st.sampled_from(ALPHABET))
            if kind == "insert":
                text = text[:at] + new + text[at:]
            else:
                text = text[:at] + ("" if kind == "delete" else new) + text[at + 1:]
    return text


@SETTINGS
@given(mutated_programs())
def test_mutated_programs_never_crash(text):
    check_result(text, *run(text))


# --- (c) the parse with alc's scan of the tokens is Lark's ------------------------

def lark_parse(text: str):
    """The statements as Lark's contextual lexer and parser give them, or None."""
    try:
        return list(_run(text, "start", PATH))
    except UnexpectedInput:
        return None


def check_scan(text: str) -> None:
    # The scan gives the statements Lark gives, or gives up and leaves the text to
    # Lark (which then reports its errors).
    fast = _run_fast(text, PATH)
    if fast is not None:
        assert list(fast) == lark_parse(text)


@SETTINGS
@given(programs())
def test_valid_programs_scan_as_lark_lexes_them(program):
    text, _ = program
    check_scan(text)
    assert _run_fast(text, PATH) is not None


@SETTINGS
@given(st.one_of(mutated_programs(), token_soup, st.text(alphabet=ALPHABET, max_size=200)))
def test_any_text_scans_as_lark_lexes_it_or_is_left_to_lark(text):
    check_scan(text)


@pytest.mark.parametrize("text", [
    "", "% only a comment", "%* a block\ncomment *%", "sorts\r\n  a.\r\n", "sorts\ta.\t",
    "objects\n  goal : robot.\n",                 # a keyword as a name: an error either way
    "sorts iffy, causes_x, basic_. objects i_f : iffy.",
    "sorts n = -2..2.\nsorts s :: t.", "sorts a.\n%* two\nlines *% sorts b.",
    "laws\n  f(X + 1) if g(X), X != 2, (X) <= 3.\n  r: f :+ g.", "sorts é.", "sorts a",
])
def test_edge_texts_scan_as_lark_lexes_them(text):
    check_scan(text)


def test_every_shipped_file_is_scanned():
    for path in sorted(ROOT.glob("domains/*/*.al")):
        text = path.read_text(encoding="utf-8")
        assert _run_fast(text, PATH) is not None, path
        check_scan(text)
