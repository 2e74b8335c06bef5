"""Example-based tests of alc.parse.parse: the AST built from small snippets, with
spans, and the syntax diagnostics by code and span (never by message wording)."""

from __future__ import annotations

import pytest

from alc import ast
from alc.diagnostics import CODES, Diagnostics
from alc.parse import parse

PATH = "t.al"


def run(text: str) -> tuple[ast.Document, Diagnostics]:
    diagnostics = Diagnostics()
    document = parse(text, PATH, diagnostics)
    assert isinstance(document, ast.Document)
    return document, diagnostics


def items(text: str) -> tuple:
    document, diagnostics = run(text)
    assert [d.code for d in diagnostics] == []
    return document.items


def one(text: str):
    (item,) = items(text)
    return item


def span(line: int, column: int, end_line: int, end_column: int) -> ast.Span:
    return ast.Span(PATH, line, column, end_line, end_column)


def pos(node) -> tuple[int, int, int, int]:
    s = node.span
    return (s.line, s.column, s.end_line, s.end_column)


def codes(text: str) -> list[tuple[str, int, int, int, int]]:
    """Each diagnostic as (code, line, column, end_line, end_column)."""
    _, diagnostics = run(text)
    return [(d.code, *pos(d)) for d in diagnostics]


# --- documents -----------------------------------------------------------------

@pytest.mark.parametrize("text", ["", "   \n\n", "% only a comment", "%* only\na block *%"])
def test_empty_files(text):
    document, diagnostics = run(text)
    assert document.items == () and len(diagnostics) == 0
    assert document.path == PATH and document.text == text


def test_empty_sections():
    assert items("sorts objects statics fluents actions laws initially history goal") == ()


def test_sections_may_repeat_and_come_in_any_order():
    kinds = [type(i) for i in items("laws f. sorts a. laws g. sorts b.")]
    assert kinds == [ast.StateConstraint, ast.SortDecl, ast.StateConstraint, ast.SortDecl]


# --- signature -----------------------------------------------------------------

def test_root_sorts():
    item = one("sorts robot, place.")
    assert isinstance(item, ast.SortDecl)
    assert pos(item) == (1, 7, 1, 20)
    assert [n.name for n in item.names] == ["robot", "place"]
    assert all(isinstance(n, ast.Ident) for n in item.names)
    assert [pos(n) for n in item.names] == [(1, 7, 1, 12), (1, 14, 1, 19)]
    assert item.parents == ()


def test_subsorts():
    item = one("sorts\n  box, crate :: thing.")
    assert isinstance(item, ast.SortDecl)
    assert pos(item) == (2, 3, 2, 23)
    assert [n.name for n in item.names] == ["box", "crate"]
    assert [p.name for p in item.parents] == ["thing"]
    assert pos(item.parents[0]) == (2, 17, 2, 22)


def test_range_sort_with_negative_bounds():
    item = one("sorts t = -3..3.")
    assert isinstance(item, ast.RangeSort)
    assert pos(item) == (1, 7, 1, 17)
    assert item.name.name == "t" and pos(item.name) == (1, 7, 1, 8)
    assert (item.low, item.high) == (-3, 3)


@pytest.mark.parametrize("text, low, high", [
    ("sorts t = 0..10.", 0, 10),
    ("sorts t = -10..-2.", -10, -2),
    ("sorts t = 5 .. 1.", 5, 1),
])
def test_range_sort_bounds(text, low, high):
    item = one(text)
    assert (item.low, item.high) == (low, high)


def test_object_decl():
    item = one("objects r1, r2 : robot.")
    assert isinstance(item, ast.ObjectDecl)
    assert pos(item) == (1, 9, 1, 24)
    assert [n.name for n in item.names] == ["r1", "r2"]
    assert item.sort.name == "robot" and pos(item.sort) == (1, 18, 1, 23)


def test_static_decl():
    item = one("statics link(place, place).")
    assert isinstance(item, ast.SignatureDecl)
    assert item.kind == "static"
    assert pos(item) == (1, 9, 1, 28)
    assert item.name.name == "link" and pos(item.name) == (1, 9, 1, 13)
    assert [a.name for a in item.args] == ["place", "place"]
    assert [pos(a) for a in item.args] == [(1, 14, 1, 19), (1, 21, 1, 26)]


def test_static_decl_without_arguments():
    item = one("statics sunny.")
    assert (item.kind, item.name.name, item.args) == ("static", "sunny", ())


@pytest.mark.parametrize("section, kind", [
    ("fluents", "basic"), ("fluents", "defined"),
    ("actions", "agent"), ("actions", "exogenous"),
])
def test_kinded_decls(section, kind):
    text = f"{section} {kind} p(robot)."
    item = one(text)
    assert isinstance(item, ast.SignatureDecl)
    assert item.kind == kind
    start = len(section) + 2
    assert pos(item) == (1, start, 1, len(text) + 1)
    assert item.name.name == "p"
    assert pos(item.name) == (1, start + len(kind) + 1, 1, start + len(kind) + 2)
    assert [a.name for a in item.args] == ["robot"]


def test_fluents_and_actions_together():
    kinds = [(i.kind, i.name.name, len(i.args)) for i in
             items("fluents basic at(robot, place). defined near.\n"
                   "actions agent move(robot). exogenous storm.")]
    assert kinds == [("basic", "at", 2), ("defined", "near", 0),
                     ("agent", "move", 1), ("exogenous", "storm", 0)]


# --- laws ----------------------------------------------------------------------

def test_causal_law():
    item = one("laws move(R, P) causes at(R, P) if -busy(R), P != Q.")
    assert isinstance(item, ast.CausalLaw)
    assert pos(item) == (1, 6, 1, 53)
    action = item.action
    assert isinstance(action, ast.Atom) and action.name == "move"
    assert pos(action) == (1, 6, 1, 16)
    assert [type(a) for a in action.args] == [ast.Variable, ast.Variable]
    assert [(a.name, pos(a)) for a in action.args] == [("R", (1, 11, 1, 12)), ("P", (1, 14, 1, 15))]
    head = item.head
    assert isinstance(head, ast.Literal) and not head.negated
    assert head.atom.name == "at" and pos(head) == (1, 24, 1, 32)
    busy, comparison = item.body
    assert isinstance(busy, ast.Literal) and busy.negated
    assert pos(busy) == (1, 36, 1, 44) and pos(busy.atom) == (1, 37, 1, 44)
    assert isinstance(comparison, ast.Comparison)
    assert comparison.op == "!=" and pos(comparison) == (1, 46, 1, 52)
    assert (comparison.left.name, comparison.right.name) == ("P", "Q")


def test_causal_law_without_body_and_with_negated_head():
    item = one("laws stop causes -moving.")
    assert isinstance(item, ast.CausalLaw)
    assert item.head.negated and item.head.atom.name == "moving"
    assert item.body == ()


def test_law_spanning_lines():
    item = one("laws a causes b\n  if c.")
    assert pos(item) == (1, 6, 2, 8)


def test_state_constraint():
    item = one("laws -at(R, P) if at(R, Q), P != Q.")
    assert isinstance(item, ast.StateConstraint)
    assert pos(item) == (1, 6, 1, 36)
    assert item.head.negated and item.head.atom.name == "at"
    assert [type(c) for c in item.body] == [ast.Literal, ast.Comparison]


def test_fact_is_a_state_constraint_without_body():
    item = one("laws link(a, b).")
    assert isinstance(item, ast.StateConstraint)
    assert item.body == ()
    assert [type(a) for a in item.head.atom.args] == [ast.Constant, ast.Constant]
    assert [pos(a) for a in item.head.atom.args] == [(1, 11, 1, 12), (1, 14, 1, 15)]


def test_impossible():
    item = one("laws impossible a, b(X) if f.")
    assert isinstance(item, ast.Impossible)
    assert pos(item) == (1, 6, 1, 30)
    assert [a.name for a in item.actions] == ["a", "b"]
    assert pos(item.actions[0]) == (1, 17, 1, 18)
    assert pos(item.actions[1]) == (1, 20, 1, 24)
    (condition,) = item.body
    assert condition.atom.name == "f" and pos(condition) == (1, 28, 1, 29)


def test_impossible_without_body():
    item = one("laws impossible go(X).")
    assert isinstance(item, ast.Impossible) and item.body == ()


@pytest.mark.parametrize("op", ["!=", "<=", ">=", "=", "<", ">"])
def test_comparison_operators(op):
    (comparison,) = one(f"goal X {op} 3.").body
    assert isinstance(comparison, ast.Comparison) and comparison.op == op
    assert isinstance(comparison.right, ast.Integer) and comparison.right.value == 3


def test_comparison_of_constant_and_arithmetic():
    (comparison,) = one("goal a < X + 1.").body
    assert isinstance(comparison.left, ast.Constant)
    assert isinstance(comparison.right, ast.BinaryOp) and comparison.right.op == "+"


# --- terms ---------------------------------------------------------------------

def test_arithmetic_term():
    (arg,) = one("laws f(X+1).").head.atom.args
    assert isinstance(arg, ast.BinaryOp) and arg.op == "+"
    assert pos(arg) == (1, 8, 1, 11)
    assert isinstance(arg.left, ast.Variable) and arg.left.name == "X"
    assert pos(arg.left) == (1, 8, 1, 9)
    assert isinstance(arg.right, ast.Integer) and arg.right.value == 1
    assert pos(arg.right) == (1, 10, 1, 11)


def test_precedence_and_parentheses():
    (arg,) = one("laws f(X - 2 * (Y + 1)).").head.atom.args
    assert arg.op == "-" and pos(arg) == (1, 8, 1, 23)
    product = arg.right
    assert product.op == "*" and pos(product) == (1, 12, 1, 23)
    assert product.left == ast.Integer(span(1, 12, 1, 13), 2)
    assert product.right.op == "+" and pos(product.right) == (1, 17, 1, 22)


def test_subtraction_is_left_associative():
    (arg,) = one("laws f(X - Y - 1).").head.atom.args
    assert arg.op == "-" and arg.right == ast.Integer(span(1, 16, 1, 17), 1)
    assert arg.left.op == "-"
    assert (arg.left.left.name, arg.left.right.name) == ("X", "Y")


def test_term_kinds():
    args = one("laws f(X, c, 42, X*Y).").head.atom.args
    assert [type(a) for a in args] == [ast.Variable, ast.Constant, ast.Integer, ast.BinaryOp]
    assert args[1] == ast.Constant(span(1, 11, 1, 12), "c")
    assert args[2] == ast.Integer(span(1, 14, 1, 16), 42)
    assert args[3].op == "*"


def test_very_long_sum_does_not_overflow_the_stack():
    # regression: the recursive Transformer raised RecursionError on ~1000 terms
    document, diagnostics = run("laws f(" + "+".join(["1"] * 3000) + ").")
    assert len(diagnostics) == 0
    (item,) = document.items
    assert item.head.atom.args[0].op == "+"


# --- scenarios -----------------------------------------------------------------

def test_initial_fact():
    item = one("initially -f(a).")
    assert isinstance(item, ast.InitialFact)
    assert pos(item) == (1, 11, 1, 17)
    assert item.literal.negated and pos(item.literal) == (1, 11, 1, 16)
    assert item.literal.atom.name == "f"


@pytest.mark.parametrize("truth, value", [("true", True), ("false", False)])
def test_observation(truth, value):
    text = f"history obs(at(r, p), {truth}, 2)."
    item = one(text)
    assert isinstance(item, ast.Observation)
    assert pos(item) == (1, 9, 1, len(text) + 1)
    assert item.atom.name == "at" and pos(item.atom) == (1, 13, 1, 21)
    assert item.value is value and item.step == 2


def test_happening():
    item = one("history\nhpd(move(r), 0).")
    assert isinstance(item, ast.Happening)
    assert pos(item) == (2, 1, 2, 17)
    assert item.atom.name == "move" and pos(item.atom) == (2, 5, 2, 12)
    assert item.step == 0


def test_goal():
    item = one("goal at(r, X), X >= 1.")
    assert isinstance(item, ast.Goal)
    assert pos(item) == (1, 6, 1, 23)
    literal, comparison = item.body
    assert isinstance(literal, ast.Literal) and isinstance(comparison, ast.Comparison)


# --- comments ------------------------------------------------------------------

def test_line_comments():
    document = items("% a header\nsorts a. % b c d.\n  e. % the end")
    assert [[n.name for n in i.names] for i in document] == [["a"], ["e"]]
    assert pos(document[1]) == (3, 3, 3, 5)


def test_block_comments():
    document = items("sorts a.\n%* sorts b.\nobjects x : a. *%\nc. %**% d.")
    assert [[n.name for n in i.names] for i in document] == [["a"], ["c"], ["d"]]
    assert pos(document[1]) == (4, 1, 4, 3)


def test_comment_inside_a_statement():
    item = one("laws a causes % why\n b %* really *% if c.")
    assert isinstance(item, ast.CausalLaw)
    assert pos(item) == (1, 6, 2, 22)


# --- diagnostics ---------------------------------------------------------------

def test_syntax_error():
    assert codes("sorts a b.") == [("S101", 1, 9, 1, 10)]


def test_variable_where_a_name_belongs():
    assert codes("objects X : t.") == [("S101", 1, 9, 1, 10)]


def test_missing_period_at_end_of_file():
    assert codes("sorts a") == [("S102", 1, 7, 1, 8)]
    assert codes("sorts a, bc\n\n") == [("S102", 1, 11, 1, 12)]


def test_missing_period_at_end_of_file_before_a_comment():
    # regression: the span was put at the end of the trailing comment
    assert codes("sorts a % a comment\n") == [("S102", 1, 7, 1, 8)]
    assert codes("sorts a %* a\nblock *%") == [("S102", 1, 7, 1, 8)]


def test_missing_period_mid_file():
    document, diagnostics = run("sorts a\nb.")
    assert [(d.code, *pos(d)) for d in diagnostics] == [("S102", 1, 7, 1, 8)]
    (item,) = document.items  # the next statement still parses
    assert item.names[0].name == "b" and pos(item) == (2, 1, 2, 3)


def test_missing_period_before_a_comment_mid_file():
    document, diagnostics = run("fluents basic f % first\n% more\nbasic g.")
    assert [(d.code, *pos(d)) for d in diagnostics] == [("S102", 1, 15, 1, 16)]
    assert [i.name.name for i in document.items] == ["g"]


def test_missing_period_before_a_section():
    document, diagnostics = run("sorts a\nobjects x : a.")
    assert [(d.code, *pos(d)) for d in diagnostics] == [("S102", 1, 7, 1, 8)]
    assert [type(i) for i in document.items] == [ast.ObjectDecl]


@pytest.mark.parametrize("neck", [":-", "<-"])
def test_neck_instead_of_if(neck):
    # regression: the span covered only `:`, and `<-` was a plain S101
    assert codes(f"laws f {neck} g.") == [("S103", 1, 8, 1, 10)]


def test_neck_is_reported_once_when_the_statement_runs_on():
    # regression (found by hypothesis): the statement ran on past the `:-` into a
    # section keyword, and each later error in it reported the same S103 again
    text = "actions agent a(a). laws\n%* a block\ncomment :-%\nactions agent a. actions "
    assert codes(text) == [("S103", 3, 9, 3, 11)]


def test_unexpected_character():
    document, diagnostics = run("sorts a.\n# b.\nc.")
    assert [(d.code, *pos(d)) for d in diagnostics] == [("S104", 2, 1, 2, 2)]
    assert [i.names[0].name for i in document.items] == ["a", "c"]


@pytest.mark.parametrize("text, where", [
    ("laws f(", (1, 7, 1, 8)),
    ("laws a causes", (1, 13, 1, 14)),
    ("sorts t = 1..", (1, 13, 1, 14)),
    ("laws f(X", (1, 8, 1, 9)),  # regression: was S102 though `)` is missing
    ("sorts a.\nlaws h(\n\n", (2, 7, 2, 8)),
])
def test_unexpected_end(text, where):
    assert codes(text) == [("S105", *where)]


@pytest.mark.parametrize("text, where", [
    ("objects\n goal : robot.", (2, 2, 2, 6)),
    ("objects sorts : t.", (1, 9, 1, 14)),
    ("sorts goal.", (1, 7, 1, 11)),
    ("laws impossible.", (1, 6, 1, 16)),
])
def test_keyword_used_as_name(text, where):
    # regression: these were S101 at the token after the keyword
    assert codes(text) == [("S106", *where)]


def test_keyword_used_as_name_keeps_the_rest():
    document, diagnostics = run("sorts robot.\nobjects\n goal : robot.\n r : robot.")
    assert [d.code for d in diagnostics] == ["S106"]
    assert [type(i) for i in document.items] == [ast.SortDecl, ast.ObjectDecl]
    assert document.items[1].names[0].name == "r"


def test_every_broken_statement_is_reported():
    text = ("sorts a.\n"
            "objects x : a\n"        # missing period
            "y : a.\n"
            "laws f :- g.\n"          # neck
            "h <- i.\n"               # neck
            "k(X) causes.\n"          # syntax error
            "m # n.\n"                # unexpected character
            "ok.\n"
            "goal f")                 # missing period at the end
    document, diagnostics = run(text)
    assert [(d.code, *pos(d)) for d in diagnostics] == [
        ("S102", 2, 13, 2, 14),
        ("S103", 4, 8, 4, 10),
        ("S103", 5, 3, 5, 5),
        ("S101", 6, 12, 6, 13),
        ("S104", 7, 3, 7, 4),
        ("S102", 9, 6, 9, 7),
    ]
    names = [type(i).__name__ for i in document.items]
    assert names == ["SortDecl", "ObjectDecl", "StateConstraint"]
    assert [n.name for n in document.items[1].names] == ["y"]
    assert document.items[2].head.atom.name == "ok"


def test_errors_on_one_line():
    assert codes("sorts a b. c d. e f.") == [
        ("S101", 1, 9, 1, 10), ("S101", 1, 14, 1, 15), ("S101", 1, 19, 1, 20)]


def test_diagnostics_carry_registered_codes_and_names():
    _, diagnostics = run("sorts a b.\nlaws f :- g.\n#\nobjects sorts : t.\nlaws h(")
    assert {d.code for d in diagnostics} == {"S101", "S103", "S104", "S105", "S106"}
    for d in diagnostics:
        assert CODES[d.code].name == d.name
        assert d.span.path == PATH
        assert d.severity == "error"


def test_expected_terminals_are_named_for_people():
    # regression: the grammar's `_IF` terminal leaked into the message
    _, diagnostics = run("laws a causes b c.")
    (d,) = diagnostics
    assert d.code == "S101" and pos(d) == (1, 17, 1, 18)
    assert "_IF" not in d.message


# --- recovery regressions ------------------------------------------------------

def test_section_keyword_as_last_name_before_missing_period():
    # regression: recovery blanked nothing, so the same S102 came 50 times
    document, diagnostics = run("sorts a :: sorts\nb.")
    assert [(d.code, *pos(d)) for d in diagnostics] == [("S102", 1, 16, 1, 17)]
    assert [i.names[0].name for i in document.items] == ["b"]


def test_section_keyword_as_last_name_at_end_of_file():
    # regression: as above, 50 copies of one S102
    assert codes("sorts a :: sorts") == [("S102", 1, 16, 1, 17)]


def test_end_of_file_after_a_blanked_statement():
    # regression: the end was taken from the original text, so S105 pointed at the
    # blanked `y` and then repeated 49 times
    assert codes("laws f(goal, x y") == [("S101", 1, 16, 1, 17), ("S105", 1, 11, 1, 12)]


def test_range_with_missing_upper_bound_is_one_error():
    # regression: recovery cut `..` in two and reported a second, S101, error
    assert codes("sorts t = 1..") == [("S105", 1, 13, 1, 14)]


def test_recovery_stops_at_the_next_section():
    # regression: blanking ran on to the next period, swallowing the section header
    # and the first statement of the next section, with any error in it
    document, diagnostics = run("sorts a b\nobjects x : a.")
    assert [(d.code, *pos(d)) for d in diagnostics] == [("S101", 1, 9, 1, 10)]
    assert [type(i) for i in document.items] == [ast.ObjectDecl]
    assert codes("laws f.\n#\nobjects sorts : t.") == [
        ("S104", 2, 1, 2, 2), ("S106", 3, 9, 3, 14)]


def test_anonymous_terminals_are_shown_by_their_text():
    # regression: `..` was described as `__ANON_1`
    _, diagnostics = run("sorts t = 1.")
    (d,) = diagnostics
    assert d.code == "S101" and "`..`" in d.message and "__ANON" not in d.message


def test_too_many_errors_stops():
    _, diagnostics = run("sorts\n" + "a b.\n" * 80)
    assert 1 <= len(diagnostics) <= 50
    assert {d.code for d in diagnostics} == {"S101"}
    assert len({d.span for d in diagnostics}) == len(diagnostics)


def test_the_parser_is_kept_in_the_users_cache_and_rebuilt_from_a_bad_file(tmp_path, monkeypatch):
    from alc import parse as module

    text = "sorts\n  room :: location.\n\nfluents\n  basic at(room).\n"
    expected = items(text)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    cache = tmp_path / "alc" / "parser.json"
    try:
        module.parser.cache_clear()
        assert items(text) == expected and cache.stat().st_size > 0
        module.parser.cache_clear()
        assert items(text) == expected   # loaded from the file
        cache.write_bytes(b"not a parser\n")
        module.parser.cache_clear()
        assert items(text) == expected and cache.read_bytes() != b"not a parser\n"
        monkeypatch.setenv("XDG_CACHE_HOME", str(cache))   # a file: no folder can be made there
        module.parser.cache_clear()
        assert items(text) == expected
        monkeypatch.setenv("XDG_CACHE_HOME", "relative")    # ignored, as the XDG specification asks
        monkeypatch.setenv("HOME", str(tmp_path / "home"))
        assert module._cache_file() == str(tmp_path / "home" / ".cache" / "alc" / "parser.json")
    finally:
        module.parser.cache_clear()


def test_the_scan_uses_the_lexers_of_the_parser_it_feeds():
    # Two builds of the parser may number their states differently: the scan of
    # each build looks its lexers up in that build, and feeds that build.
    from lark import Lark

    from alc import parse as module

    text = "laws\n  false if f, X = 1.\n  impossible a if -g.\nobjects\n  i_f : s.\n"
    fresh = Lark(module.grammar(), transformer=module._BUILDER, **module.LARK_OPTIONS)
    scans = [module._tokens(fresh), module._tokens(module.parser())]
    assert scans[0] is not scans[1] and None not in scans
    with module._PARSING:
        module._BUILDER.path = PATH
        assert list(scans[0](text)) == list(fresh.parse(text, start="start"))
    assert list(module._run_fast(text, PATH)) == list(module._run(text, "start", PATH))
