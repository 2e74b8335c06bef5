"""Declarations: the sorted signature built from the sort, object, static, fluent
and action declarations of a domain and its scenario, with the checks on names
(reserved, duplicate, undeclared sorts, cycles in the hierarchy).

``Declarations`` is the first half of the checker; ``alc.check`` goes on to the laws.
"""

from __future__ import annotations

from alc import ast
from alc.diagnostics import Diagnostics, suggest
from alc.parse import KEYWORDS
from alc.signature import INTEGERS, RANGE_BOUNDS, RANGE_LIMIT, Constant, Predicate, Signature, Sort, countable

RESERVED_PREFIX = "alc_"
# The predicates of the textbook's translation that the compiled program writes
# with their own names (its interface: what readers of an answer set, the history
# and the planning module look for), by arity. Only sorts and statics are written
# as the user names them, so only a sort or a static of the same name and arity
# could be taken for one of them; every other name the compiler invents starts
# with RESERVED_PREFIX, the step parameter of its parts too (alc.names.STEP).
RESERVED_NAMES = {
    ("holds", 2), ("occurs", 2), ("obs", 3), ("hpd", 2), ("fluent", 2), ("action", 2),
    ("expl", 2), ("step", 1), ("goal", 1), ("success", 1), ("query", 1),
}
DOMAIN, SCENARIO = "domain", "scenario"


class Declarations:
    """Builds the signature; reports every problem with a declaration."""

    def __init__(self, diagnostics: Diagnostics):
        self.diagnostics = diagnostics
        self.signature = Signature()
        self.rule_names: dict[str, ast.Span] = {}

    def _allowed(self, ident: ast.Ident, arity: int | None = None) -> bool:
        """Not a reserved name; reported if it is. ``arity``: that of a sort (1)
        or a static, which the compiled program writes under the name given."""
        name = ident.name
        if not (name.startswith(RESERVED_PREFIX) or (name, arity) in RESERVED_NAMES or name in KEYWORDS):
            return True
        if name.startswith(RESERVED_PREFIX):
            why = "the prefix `alc_` is reserved for names the compiler invents"
        elif name in KEYWORDS:
            why = f"`{name}` is a keyword of AL"
        else:
            why = (f"the compiled program has a predicate `{name}/{arity}` of its own (the textbook's "
                   "translation), and a sort or a static is written under the name it is given "
                   "(a fluent, an action or an object may be named so)")
        self.diagnostics.report("reserved-name", ident.span, f"`{name}` cannot be declared: {why}",
                                help=f"rename it, e.g. `my_{name}`")
        return False

    def _claim(self, ident: ast.Ident, constant: bool = False, arity: int | None = None) -> bool:
        name = ident.name
        if not self._allowed(ident, arity):
            return False
        previous = self.signature.declared(name, constant)
        if previous is not None:
            self.diagnostics.report("duplicate-declaration", ident.span,
                                    f"`{name}` is already declared at {previous}")
            return False
        return True

    def misplaced(self, item: ast.Item, role: str) -> bool:
        """Whether a statement has no place in a file of this role (reported if so)."""
        if role == SCENARIO and isinstance(item, (ast.SortDecl, ast.RangeSort, ast.SignatureDecl)):
            self.diagnostics.report("misplaced-statement", item.span,
                                    "a scenario may declare objects, but not sorts, statics, fluents or actions",
                                    help="move the declaration into the domain file")
            return True
        if role == DOMAIN and isinstance(item, ast.SCENARIO_ITEMS):
            self.diagnostics.report("misplaced-statement", item.span,
                                    "initial facts, history and goals belong in a scenario file",
                                    help="move this into a scenario file and pass it after the domain")
            return True
        return False

    def declare(self, document: ast.Document, role: str) -> None:
        sig = self.signature
        for item in document.items:
            if self.misplaced(item, role):
                continue
            if isinstance(item, ast.SortDecl):
                parents = tuple(p.name for p in item.parents)
                for ident in item.names:
                    known = sig.sorts.get(ident.name)
                    if known is not None and parents:
                        # A sort may be placed under further parents by a later statement.
                        repeated = [p for p in parents if p in known.parents]
                        if repeated:
                            self.diagnostics.report("duplicate-declaration", ident.span,
                                                    f"`{ident.name}` is already a subsort of `{repeated[0]}`")
                        merged = known.parents + tuple(p for p in parents if p not in known.parents)
                        sig.sorts[ident.name] = Sort(ident.name, merged, known.span, known.range)
                    elif self._claim(ident, arity=1):
                        sig.sorts[ident.name] = Sort(ident.name, parents, ident.span)
            elif isinstance(item, ast.RangeSort):
                if item.low not in RANGE_BOUNDS or item.high not in RANGE_BOUNDS:
                    self.diagnostics.report(
                        "integer-out-of-range", item.span,
                        f"a bound of the range is beyond what clingo counts through, from"
                        f" {RANGE_BOUNDS.start} to {RANGE_BOUNDS.stop - 1} (its integers end at"
                        f" {INTEGERS.stop - 1}, where an interval never ends)")
                elif item.low > item.high:
                    self.diagnostics.report("empty-range", item.span,
                                            f"the range {item.low}..{item.high} has no values",
                                            help=f"write {item.high}..{item.low}")
                elif not countable((item.low, item.high)):
                    self.diagnostics.report("large-range", item.span,
                                            f"the range has {item.high - item.low + 1:,} values; at most"
                                            f" {RANGE_LIMIT:,} can be ground")
                parents = tuple(p.name for p in item.parents)
                known = sig.sorts.get(item.name.name)
                if known is not None and known.range is None and known.parents:
                    # Placed under a parent by a `::` statement before its range: the
                    # range completes that sort (sections come in any order).
                    merged = known.parents + tuple(p for p in parents if p not in known.parents)
                    sig.sorts[item.name.name] = Sort(known.name, merged, known.span, (item.low, item.high))
                elif self._claim(item.name, arity=1):
                    sig.sorts[item.name.name] = Sort(item.name.name, parents, item.name.span,
                                                     (item.low, item.high))
        for item in document.items:
            if isinstance(item, ast.ObjectDecl):
                for ident in item.names:
                    if self._claim(ident, constant=True):
                        sig.constants[ident.name] = Constant(ident.name, item.sort.name, ident.span)
            elif isinstance(item, ast.SignatureDecl) and role == DOMAIN:
                if item.value is not None and item.kind != "basic":
                    # Its uniqueness law would negate it in a head (C122).
                    self.diagnostics.report("functional-not-basic", item.value.span,
                                            f"only a basic fluent can be functional; `{item.name.name}` is {item.kind}",
                                            help=f"declare the value as an argument: `{item.name.name}(..., "
                                                 f"{item.value.name})`, and its laws say which one holds")
                    continue
                # A functional fluent's value is its last argument.
                args = item.args + ((item.value,) if item.value is not None else ())
                if self._claim(item.name, arity=len(args) if item.kind == "static" else None):
                    sig.predicates[item.name.name] = Predicate(
                        item.name.name, item.kind, tuple(a.name for a in args), item.name.span)
        self._pending_sort_refs = getattr(self, "_pending_sort_refs", [])
        for item in document.items:
            if isinstance(item, (ast.SortDecl, ast.RangeSort)):
                self._pending_sort_refs.extend(item.parents)
            elif isinstance(item, ast.ObjectDecl):
                self._pending_sort_refs.append(item.sort)
            elif isinstance(item, ast.SignatureDecl) and role == DOMAIN:
                self._pending_sort_refs.extend(item.args + ((item.value,) if item.value is not None else ()))

    def finish_signature(self) -> None:
        sig = self.signature
        for ident in getattr(self, "_pending_sort_refs", []):
            if ident.name not in sig.sorts:
                self.diagnostics.report("undeclared-sort", ident.span, f"`{ident.name}` is not a declared sort",
                                        help=suggest(ident.name, sig.sorts))
        # Only declared parents are kept, so a reported mistake does not cascade.
        for name, sort in list(sig.sorts.items()):
            kept = tuple(p for p in sort.parents if p in sig.sorts)
            if kept != sort.parents:
                sig.sorts[name] = Sort(sort.name, kept, sort.span, sort.range)
        self._break_cycles()
        for name, constant in list(sig.constants.items()):
            if constant.sort not in sig.sorts:
                del sig.constants[name]
            elif sig.sorts[constant.sort].range is not None:
                self.diagnostics.report("wrong-sort", constant.span,
                                        f"`{constant.sort}` is an integer range; its objects are its integers")
                del sig.constants[name]

    def _break_cycles(self) -> None:
        """C130 for each cycle of the sort hierarchy, broken where it closes. A
        depth-first search with its own stack: a chain of 1,000 subsorts overflowed
        Python's."""
        sig = self.signature
        state: dict[str, int] = {}
        for root in sorted(sig.sorts):
            if state.get(root) is not None:
                continue
            state[root] = 1
            stack = [(root, sig.sorts[root], 0)]   # a sort, as at its visit, and its next parent
            while stack:
                name, sort, index = stack[-1]
                if index == len(sort.parents):
                    state[name] = 2
                    stack.pop()
                    continue
                stack[-1] = (name, sort, index + 1)
                parent = sort.parents[index]
                if state.get(parent) == 1:
                    path = [entry[0] for entry in stack[:-1]]
                    cycle = path[path.index(parent):] + [name, parent] if parent in path else [name, parent]
                    self.diagnostics.report("sort-cycle", sort.span,
                                            "the sort hierarchy has a cycle: " + " :: ".join(cycle))
                    sig.sorts[name] = Sort(sort.name, tuple(p for p in sort.parents if p != parent),
                                           sort.span, sort.range)
                elif state.get(parent) is None:
                    state[parent] = 1
                    stack.append((parent, sig.sorts[parent], 0))
