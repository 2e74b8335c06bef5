"""What the language server answers about a place in an .al file: the name written
there, its declaration, what may be typed, and the outline of the file.

Positions are alc's own (1-based lines and columns, counted in characters);
alc/lsp/server.py converts them to and from the editor's.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

from alc import ast
from alc.lsp.source import Entry, Source, shift
from alc.parse import KEYWORDS
from alc.signature import Predicate, Signature

KIND_WORDS = {"static": "static", "basic": "basic fluent", "defined": "defined fluent",
              "agent": "agent action", "exogenous": "exogenous action"}
LAW_WORDS = {ast.CausalLaw: "causal law", ast.StateConstraint: "state constraint",
             ast.Impossible: "executability condition", ast.Constraint: "constraint",
             ast.CrRule: "CR rule", ast.Default: "default", ast.Preference: "preference",
             ast.DefaultException: "exception",
             ast.InitialFact: "initially", ast.Observation: "observation",
             ast.Happening: "happening", ast.Goal: "goal"}
_VARIABLE = re.compile(r"(?<![A-Za-z0-9_])[A-Z][A-Za-z0-9_]*")


@dataclass(frozen=True)
class Name:
    """A name written in a statement: what it names, and where (file coordinates)."""

    kind: str        # sort | object | predicate | variable | rule
    name: str
    span: ast.Span
    item: ast.Item   # the statement, in file coordinates


@dataclass
class Symbol:
    name: str
    kind: str        # section | sort | object | static | fluent | action | law | rule
    detail: str
    span: ast.Span
    selection: ast.Span
    children: list["Symbol"] = field(default_factory=list)


def names_in(node):
    """(kind, name, span) for every name written in a statement, in order."""
    if isinstance(node, ast.SortDecl):
        for ident in node.names + node.parents:
            yield "sort", ident.name, ident.span
    elif isinstance(node, ast.RangeSort):
        yield "sort", node.name.name, node.name.span
        for ident in node.parents:
            yield "sort", ident.name, ident.span
    elif isinstance(node, ast.ObjectDecl):
        for ident in node.names:
            yield "object", ident.name, ident.span
        yield "sort", node.sort.name, node.sort.span
    elif isinstance(node, ast.SignatureDecl):
        yield "predicate", node.name.name, node.name.span
        for ident in node.args + ((node.value,) if node.value is not None else ()):
            yield "sort", ident.name, ident.span
    elif isinstance(node, ast.Preference):
        yield "rule", node.preferred.name, node.preferred.span
        yield "rule", node.over.name, node.over.span
    elif isinstance(node, ast.DefaultException):
        s = node.instance.span
        yield "rule", node.instance.name, ast.Span(s.path, s.line, s.column, s.line,
                                                   s.column + len(node.instance.name))
        for term in node.instance.args:
            yield from names_in(term)
        for condition in node.body:
            yield from names_in(condition)
    else:
        for child in ast.walk(node):
            if isinstance(child, (ast.CrRule, ast.Default)):
                yield "rule", child.name.name, child.name.span
            elif isinstance(child, ast.Atom):
                s = child.span
                yield "predicate", child.name, ast.Span(s.path, s.line, s.column, s.line,
                                                        s.column + len(child.name))
            elif isinstance(child, ast.Constant):
                yield "object", child.name, child.span
            elif isinstance(child, ast.Variable):
                yield "variable", child.name, child.span


def _inside(span: ast.Span, line: int, column: int) -> bool:
    # The end counts as inside: the cursor just after a word is on it.
    return (span.line, span.column) <= (line, column) <= (span.end_line, span.end_column)


def name_at(source: Source, line: int, column: int, signature: Signature | None) -> Name | None:
    """The name written at a position, if any."""
    found = source.chunk_at(line)
    if found is None:
        return None
    entry, start = found
    delta = start - entry.origin
    local = line - delta
    for item in entry.items:
        if not _inside(item.span, local, column):
            continue
        for kind, name, span in names_in(item):
            if _inside(span, local, column):
                if kind == "predicate" and signature is not None and name not in signature.predicates \
                        and name in signature.sorts:
                    kind = "sort"   # a sort in a body, `room(R)`
                return Name(kind, name, shift(span, delta), shift(item, delta))
    return None


def signature_text(predicate: Predicate) -> str:
    """`basic fluent has_location(thing, location)`."""
    args = f"({', '.join(predicate.args)})" if predicate.args else ""
    return f"{KIND_WORDS.get(predicate.kind, predicate.kind)} {predicate.name}{args}"


def sort_text(signature: Signature, name: str) -> str:
    """`sort door :: location, place`, or `sort level = 0..9`."""
    sort = signature.sorts[name]
    if sort.range is not None:
        return f"sort {name} = {sort.range[0]}..{sort.range[1]}"
    return f"sort {name}" + (f" :: {', '.join(sort.parents)}" if sort.parents else "")


def declaration(name: Name, signature: Signature | None, sources: list[Source]) -> ast.Span | None:
    """Where a name is declared: a sort, object or predicate in the signature, a
    rule by its name, a variable at its first occurrence in the statement."""
    if name.kind == "variable":
        return next(v.span for v in ast.walk(name.item)
                    if isinstance(v, ast.Variable) and v.name == name.name)
    if name.kind == "rule":
        for source in sources:
            for item in source.core_items():
                if isinstance(item, (ast.CrRule, ast.Default)) and item.name.name == name.name:
                    return item.name.span
        return None
    if signature is None:
        return None
    table = {"sort": signature.sorts, "object": signature.constants,
             "predicate": signature.predicates}[name.kind]
    return table[name.name].span if name.name in table else None


def hover_text(name: Name, signature: Signature | None, variable_sorts=None) -> str | None:
    """Markdown: the name's declaration as AL states it, and where it is declared."""
    if signature is None:
        return None
    where = None
    if name.kind == "predicate" and name.name in signature.predicates:
        predicate = signature.predicates[name.name]
        text, where = signature_text(predicate), predicate.span
    elif name.kind == "sort" and name.name in signature.sorts:
        text, where = sort_text(signature, name.name), signature.sorts[name.name].span
        members = [str(m) for m in signature.members(name.name)]
        if members:
            shown = ", ".join(members[:12]) + (", ..." if len(members) > 12 else "")
            text += f"\n% objects: {shown}"
    elif name.kind == "object" and name.name in signature.constants:
        constant = signature.constants[name.name]
        text, where = f"object {constant.name} : {constant.sort}", constant.span
    elif name.kind == "variable":
        sorts = (variable_sorts or {}).get(name.name)
        text = f"variable {name.name}" + (f" : {', '.join(sorts)}" if sorts else
                                          "  % its sort is not inferred")
    else:
        return None
    out = f"```al\n{text}\n```"
    if where is not None:
        out += f"\n\ndeclared at {Path(where.path).name}:{where.line}"
    return out


def completions(source: Source, line: int, signature: Signature | None) -> list[tuple[str, str, str]]:
    """(label, kind, detail): AL's keywords, every declared name, and the variables
    of the statement at the line (from its text, since it may not parse yet)."""
    items = [(word, "keyword", "keyword") for word in sorted(KEYWORDS)]
    if signature is not None:
        items += [(name, "sort", sort_text(signature, name)) for name in signature.sorts]
        items += [(c.name, "object", f"object {c.name} : {c.sort}") for c in signature.constants.values()]
        for p in signature.predicates.values():
            kind = "static" if p.kind == "static" else "fluent" if p.is_fluent else "action"
            items.append((p.name, kind, signature_text(p)))
    found = source.chunk_at(line)
    if found is not None:
        for variable in dict.fromkeys(_VARIABLE.findall(found[0].text)):
            items.append((variable, "variable", "variable"))
    return items


def statement_text(entry: Entry, span: ast.Span, limit: int = 70) -> str:
    """A statement's source text on one line, its span given at the entry's origin."""
    rows = entry.text.split("\n")[span.line - entry.origin:span.end_line - entry.origin + 1]
    if not rows:
        return ""
    if len(rows) == 1:
        rows[0] = rows[0][span.column - 1:span.end_column - 1]
    else:
        rows[0], rows[-1] = rows[0][span.column - 1:], rows[-1][:span.end_column - 1]
    text = " ".join(" ".join(rows).split())
    return text if len(text) <= limit else text[:limit - 3] + "..."


def symbols(source: Source) -> list[Symbol]:
    """The outline: each section with its declarations and statements."""
    sections = [Symbol(word, "section", "", span, span) for word, span in source.sections]
    starts = [(s.span.line, s.span.column) for s in sections]
    top: list[Symbol] = []
    index = -1
    for item, delta, entry in source.items():
        position = (item.span.line + delta, item.span.column)
        while index + 1 < len(starts) and starts[index + 1] <= position:
            index += 1
        found = _item_symbols(item, delta, entry)
        (sections[index].children if index >= 0 else top).extend(found)
    for section in sections:
        if section.children:
            last = section.children[-1].span
            section.span = ast.Span(section.span.path, section.span.line, section.span.column,
                                    last.end_line, last.end_column)
    return sections + top


def _item_symbols(item, delta: int, entry: Entry) -> list[Symbol]:
    span = shift(item.span, delta)
    if isinstance(item, ast.SortDecl):
        detail = f":: {', '.join(p.name for p in item.parents)}" if item.parents else ""
        return [Symbol(i.name, "sort", detail, span, shift(i.span, delta)) for i in item.names]
    if isinstance(item, ast.RangeSort):
        parents = f" :: {', '.join(p.name for p in item.parents)}" if item.parents else ""
        return [Symbol(item.name.name, "sort", f"= {item.low}..{item.high}{parents}", span,
                       shift(item.name.span, delta))]
    if isinstance(item, ast.ObjectDecl):
        return [Symbol(i.name, "object", f": {item.sort.name}", span, shift(i.span, delta))
                for i in item.names]
    if isinstance(item, ast.SignatureDecl):
        kind = "static" if item.kind == "static" else "fluent" if item.kind in ("basic", "defined") else "action"
        args = f"({', '.join(a.name for a in item.args)})" if item.args else ""
        args += f" : {item.value.name}" if item.value is not None else ""
        return [Symbol(item.name.name, kind, f"{KIND_WORDS[item.kind]}{args}", span,
                       shift(item.name.span, delta))]
    words = LAW_WORDS.get(type(item), "statement")
    if isinstance(item, (ast.CrRule, ast.Default)):
        return [Symbol(item.name.name, "rule", f"{words}: {statement_text(entry, item.span)}",
                       span, shift(item.name.span, delta))]
    return [Symbol(statement_text(entry, item.span), "law", words, span, span)]
