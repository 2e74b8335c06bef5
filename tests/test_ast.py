"""The one traversal of the AST: ``walk`` and ``transform`` in alc/ast.py."""

import dataclasses

from alc import ast
from alc.diagnostics import Diagnostics
from alc.lsp.source import shift
from alc.parse import parse


def _document(text: str) -> ast.Document:
    diagnostics = Diagnostics()
    document = parse(text, "t.al", diagnostics)
    assert not diagnostics.has_errors, list(diagnostics)
    return document


TEXT = """sorts
  place.
objects
  a, b : place.
fluents
  basic at(place).
actions
  agent go(place).
laws
  go(L) causes at(L) if -at(L), L != a.
"""


def test_walk_visits_each_node_once_before_its_children_in_field_order():
    [law] = [i for i in _document(TEXT).items if isinstance(i, ast.CausalLaw)]
    kinds = [type(n).__name__ for n in ast.walk(law)]
    assert kinds == ["CausalLaw", "Atom", "Variable", "Literal", "Atom", "Variable",
                     "Literal", "Atom", "Variable", "Comparison", "Variable", "Constant"]
    assert not any(isinstance(n, ast.Span) for n in ast.walk(_document(TEXT)))


def test_walk_and_transform_take_a_sum_deeper_than_python_recursion():
    span = ast.Span("t.al", 1, 1, 1, 2)
    term = ast.Variable(span, "X")
    for _ in range(5_000):
        term = ast.BinaryOp(span, "+", term, ast.Integer(span, 1))
    assert sum(1 for n in ast.walk(term) if type(n) is ast.Integer) == 5_000
    assert [v.name for v in ast.variables(term)] == ["X"]
    renamed = ast.transform(term, lambda n: dataclasses.replace(n, name="Y") if type(n) is ast.Variable else n)
    assert [v.name for v in ast.variables(renamed)] == ["Y"]


def test_transform_keeps_what_does_not_change_and_rebuilds_the_path_to_what_does():
    document = _document(TEXT)
    assert ast.transform(document, lambda n: n) is document
    changed = ast.transform(document, lambda n: ast.Constant(n.span, "b") if type(n) is ast.Constant else n)
    assert changed is not document and changed.items[:-1] == document.items[:-1]
    assert all(a is b for a, b in zip(changed.items[:-1], document.items[:-1]))
    assert [n.name for n in ast.walk(changed) if type(n) is ast.Constant] == ["b"]


def test_shift_moves_every_span_of_nodes_and_diagnostics():
    document = _document(TEXT)
    moved = shift(document.items, 3)
    before = [n.span.line for n in ast.walk(document) if hasattr(n, "span")]
    after = [n.span.line for item in moved for n in ast.walk(item) if hasattr(n, "span")]
    assert after == [line + 3 for line in before[: len(after)]] and len(after) == len(before)
    diagnostic = Diagnostics().report("undeclared-fluent", document.items[-1].span, "x")
    assert shift((diagnostic,), 2)[0].span.line == document.items[-1].span.line + 2


def test_an_offset_is_a_line_and_column_counted_from_one():
    text = "sorts\n  place.\n"
    assert ast.position(text, 0) == (1, 1)
    assert ast.position(text, text.index("place")) == (2, 3)
    assert ast.position(text.encode(), text.index("place")) == (2, 3)   # bytes: columns in bytes
    assert ast.span_at("t.al", text, text.index("place"), 5) == ast.Span("t.al", 2, 3, 2, 8)
    assert ast.span_at("t.al", text, len(text), 0) == ast.Span("t.al", 3, 1, 3, 2)


def test_walk_passes_over_plain_fields_of_any_dataclass():
    @dataclasses.dataclass
    class Plain:   # annotations as types, not strings
        name: str
        count: int
        below: object

    inner = Plain("y", 2, None)
    assert list(ast.walk(Plain("x", 1, inner)))[1:] == [inner]
