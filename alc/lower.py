"""Checked model to ASP rules: the Gelfond-Kahl translation of AL.

Lowering builds ``Block``s: the rules one AL statement becomes, with the statement's
span, grouped by program part. Templates only lay them out. The step is written
``t`` inside ``#program step(t).``; the part is grounded for t = 0, 1, 2, ...,
and every rule of a transition carries ``t > 0`` so that step(0) holds only the
initial state.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache

from alc import ast
from alc.check import Checked, Guard, Model
from alc.signature import DEFINED, STATIC, Predicate

NOW = "t"
BEFORE = "t-1"


@dataclass(frozen=True, slots=True)
class Block:
    """The rules lowered from one AL statement (``span`` is None for generated ones)."""

    span: ast.Span | None
    source: str
    rules: tuple[str, ...]


@dataclass
class Lowered:
    """The domain-specific rules, by program part; the standard axioms live in the template."""

    sorts: list[Block] = field(default_factory=list)
    declarations: list[Block] = field(default_factory=list)
    statics: list[Block] = field(default_factory=list)
    static_closure: list[Block] = field(default_factory=list)
    constraints: list[Block] = field(default_factory=list)
    causal_laws: list[Block] = field(default_factory=list)
    impossibles: list[Block] = field(default_factory=list)
    restore_static: list[Block] = field(default_factory=list)    # base: defaults, CR rules, denials on statics
    restore_initial: list[Block] = field(default_factory=list)   # step(t), t = 0: on the initial state
    denials: list[Block] = field(default_factory=list)           # step(t): `false if` with fluents
    frame: list[Block] = field(default_factory=list)             # step(t): inertia of keyed fluents
    keyed: list[Block] = field(default_factory=list)             # base: the fluents with their own inertia
    framed: bool = False                                         # falsity by absence: see ``framing``
    minimize: list[Block] = field(default_factory=list)          # cardinality(t)
    heuristics: list[Block] = field(default_factory=list)        # subset(t)
    # scenario
    history: list[Block] = field(default_factory=list)
    goals: list[Block] = field(default_factory=list)
    current_step: int = 0


def lower_domain(model: Model, linear_uniqueness: bool = True, framed: bool = True) -> Lowered:
    """The rules of the system description: signature, statics and laws.
    ``linear_uniqueness`` lowers uniqueness laws to a linear encoding with the same
    answer sets (see ``uniqueness``); ``framed`` represents falsity by absence where
    that keeps the answer sets (see ``framing``). With both off, every law is
    lowered as the textbook does."""
    out = Lowered()
    sig = model.signature
    text = model.domain.text
    fluents = frozenset(p.name for p in sig.fluents())
    frame = framing(model) if framed and linear_uniqueness else None
    out.framed = frame is not None
    # The fluents whose negation a body reads as `not holds`: defined fluents
    # always (their closed world makes the two the same), basic ones when framed.
    defined = frozenset(p.name for p in sig.fluents() if p.kind == DEFINED or out.framed)
    for name in sorted(sig.sorts):
        sort = sig.sorts[name]
        rules = []
        if sort.range is not None:
            rules.append(f"{name}({sort.range[0]}..{sort.range[1]}).")
        for parent in sort.parents:
            rules.append(f"{parent}(X) :- {name}(X).")
        if rules:
            out.sorts.append(Block(sort.span, _quote(text, sort.span), tuple(rules)))
    out.sorts.extend(_objects(model.domain, model))
    for predicate in sig.predicates.values():
        if predicate.kind == STATIC:
            continue
        family = "fluent" if predicate.is_fluent else "action"
        term, guards = _schema(predicate)
        rule = f"{family}({predicate.kind}, {term})" + (f" :- {', '.join(guards)}." if guards else ".")
        out.declarations.append(Block(predicate.span, _quote(text, predicate.span), (rule,)))
    out.statics.extend(_statics(model, model.domain, fluents))
    _restorable(model, model.domain, out, fluents)
    for name in sorted(_closed_statics(model, model.domain.path)):
        predicate = sig.predicates[name]
        term, guards = _schema(predicate)
        body = ", ".join(guards + [f"not {term}"])
        out.static_closure.append(Block(None, f"closed world for the static {name}",
                                        (f"-{term} :- {body}.",)))
    for number, checked in enumerate(model.constraints):
        node = checked.node
        unique = uniqueness(checked, sig.sorts) if linear_uniqueness else None
        if unique is not None:
            keyed = frame is not None and number in frame.keyed
            out.constraints.append(Block(node.span, _quote(text, node.span),
                                         _unique_rules(unique, number, fluents, keyed)))
            if keyed:
                out.frame.append(Block(node.span, _quote(text, node.span),
                                       _moved_rules(unique, number, model, fluents, defined)))
            continue
        out.constraints.append(_block(checked, text, _rule(
            _holds(node.head, NOW), _conditions(node.body, NOW, fluents, defined),
            _safe_guards(checked, node.body, defined, sig))))
    if frame is not None and frame.keyed:
        _keyed_inertia(model, frame, out)
    for checked in model.causal_laws:
        node = checked.node
        body = [f"occurs({term_text(node.action)}, {BEFORE})"] + _conditions(node.body, BEFORE, fluents, defined)
        out.causal_laws.append(_block(checked, text, _rule(
            _holds(node.head, NOW), body + [f"{NOW} > 0"],
            _safe_guards(checked, node.body, defined, sig, (node.action,)))))
    for checked in model.impossibles:
        # The textbook's -occurs(a1, I) :- occurs(a2, I), ..., body. as a constraint:
        # the closed world for actions derives -occurs(a1, I) wherever a1 does not
        # occur, so the answer sets are the same, and the solver has fewer rules.
        node = checked.node
        body = [f"occurs({term_text(a)}, {BEFORE})" for a in node.actions] + _conditions(node.body, BEFORE, fluents, defined)
        out.impossibles.append(_block(checked, text, _rule(
            "", body + [f"{NOW} > 0"], _safe_guards(checked, node.body, defined, sig, node.actions))))
    return out


def lower_scenario(model: Model, relaxed: bool = False) -> Lowered:
    """The facts of the history and the goal of a scenario. ``relaxed`` makes each
    observation, happening and goal literal droppable, at a cost (`alc_off/1`): the
    smallest set dropped names what no explanation or plan reconciles."""
    out = Lowered(current_step=model.current_step())
    fluents = frozenset(p.name for p in model.signature.fluents())
    # A goal is checked on complete states, where `-f` and "f does not hold" agree
    # in every lowering; in a framed one `-holds` is only a caused falsity.
    absent = fluents
    document = model.documents[-1]
    text = document.text
    out.sorts.extend(_objects(document, model))
    out.statics.extend(_statics(model, document, fluents))
    _restorable(model, document, out, fluents)
    sig = model.signature
    for name in sorted(_closed_statics(model, document.path) - _closed_statics(model, model.domain.path)):
        term, guards = _schema(sig.predicates[name])
        body = ", ".join(guards + [f"not {term}"])
        out.static_closure.append(Block(None, f"closed world for the static {name}",
                                        (f"-{term} :- {body}.",)))
    for index, (checked, fact) in enumerate(history_facts(model)):
        block = _block(checked, text, fact)
        out.history.append(relax_block(block, f"record({index})") if relaxed else block)
    parts = []
    for index, checked in enumerate(model.goals, start=1):
        head = f"alc_goal({index}, {NOW})"
        parts.append(head)
        node = checked.node
        if relaxed and not any(ast.variables(c) for c in node.body):
            # A ground goal statement is relaxed literal by literal.
            rules = []
            for position, condition in enumerate(node.body):
                literal = _conditions((condition,), NOW, fluents, absent)[0]
                rules.append(f"alc_goal_part({index}, {position}, {NOW}) :- {literal}.")
                rules.append(f"alc_goal_part({index}, {position}, {NOW}) :- alc_off(goal({index}, {position})).")
                rules.append(f"{{ alc_off(goal({index}, {position})) }}.")
                rules.append(f"#minimize {{ 1@3, goal({index}, {position}) : alc_off(goal({index}, {position})) }}.")
            conjunction = ", ".join(f"alc_goal_part({index}, {p}, {NOW})" for p in range(len(node.body)))
            rules.append(f"{head} :- {conjunction}.")
            out.goals.append(Block(node.span, _quote(text, node.span), tuple(rules)))
            continue
        block = _block(checked, text, _rule(head, _conditions(node.body, NOW, fluents, absent),
                                            _safe_guards(checked, node.body, absent, model.signature)))
        out.goals.append(relax_block(block, f"goal({index})") if relaxed else block)
    if parts:
        out.goals.append(Block(None, "the goal: every goal statement holds",
                               (f"goal({NOW}) :- {', '.join(parts)}.",)))
    return out


def relax_block(block: Block, key: str) -> Block:
    """Every rule of the block holds only while `alc_off(key)` is false; switching it
    on costs one at priority 3, above CR rules (priority 1)."""
    rules = []
    for rule in block.rules:
        if rule.startswith("#"):
            rules.append(rule)
        elif rule.startswith(":- ") or " :- " in rule:
            rules.append(f"{rule[:-1]}, not alc_off({key}).")
        else:
            rules.append(f"{rule[:-1]} :- not alc_off({key}).")
    rules.append(f"{{ alc_off({key}) }}.")
    rules.append(f"#minimize {{ 1@3, {key} : alc_off({key}) }}.")
    return Block(block.span, block.source, tuple(rules))


LAWS = ("constraints", "causal_laws", "impossibles", "denials")


def relax_laws(lowered: Lowered, parts: tuple[str, ...], spans: dict[str, ast.Span]) -> Lowered:
    """The blocks of the given parts of ``lowered`` made droppable, each under a key
    `law(K)` recorded with its span in ``spans`` (shared across calls, so that a
    domain and its scenario number their laws apart). Generated blocks, with no
    span, stay as they are."""
    from dataclasses import replace

    changed = {}
    for name in parts:
        blocks = []
        for block in getattr(lowered, name):
            if block.span is None:
                blocks.append(block)
                continue
            key = f"law({len(spans)})"
            spans[key] = block.span
            blocks.append(relax_block(block, key))
        changed[name] = blocks
    return replace(lowered, **changed)


def relax_domain(lowered: Lowered) -> tuple[Lowered, dict[str, ast.Span]]:
    """The laws made droppable: state constraints, causal laws, executability
    conditions and `false if` constraints. Returns the new rules and the span of
    each key."""
    spans: dict[str, ast.Span] = {}
    return relax_laws(lowered, LAWS, spans), spans


@dataclass(frozen=True, slots=True)
class Uniqueness:
    """A state constraint `-f(.., Y2, ..) if f(.., Y1, ..), Y1 != Y2[, sorts].`: f has
    at most one value at ``position`` among the members of ``sorts``, for each
    value of the other arguments."""

    checked: Checked
    fluent: str
    position: int
    sorts: tuple[str, ...]
    distinct: tuple[str, str]           # Y1, Y2


def uniqueness(checked: Checked, sorts: dict) -> Uniqueness | None:
    """Recognise a uniqueness constraint; None for any other law. Sort literals may
    narrow any variable, but Y1 and Y2 must range over the same sorts."""
    node = checked.node
    if not isinstance(node, ast.StateConstraint) or not node.head.negated:
        return None
    atoms = [c for c in node.body if isinstance(c, ast.Literal) and c.atom.name not in sorts]
    comparisons = [c for c in node.body if isinstance(c, ast.Comparison)]
    if len(atoms) != 1 or len(comparisons) != 1 or atoms[0].negated:
        return None
    head, body, test = node.head.atom, atoms[0].atom, comparisons[0]
    if head.name != body.name or len(head.args) != len(body.args) or test.op != "!=":
        return None
    if not all(isinstance(a, ast.Variable) for a in head.args + body.args):
        return None
    differing = [i for i, (h, b) in enumerate(zip(head.args, body.args)) if h.name != b.name]
    if len(differing) != 1:
        return None
    position = differing[0]
    y1, y2 = body.args[position].name, head.args[position].name
    if {test.left.name if isinstance(test.left, ast.Variable) else None,
            test.right.name if isinstance(test.right, ast.Variable) else None} != {y1, y2}:
        return None
    others = {a.name for a in head.args} - {y2}
    if y1 in others or y2 in {a.name for a in body.args}:
        return None
    inferred = dict(checked.sorts)
    if inferred.get(y1) != inferred.get(y2):
        return None
    return Uniqueness(checked, head.name, position, inferred[y1], (y1, y2))


def _unique_rules(unique: Uniqueness, number: int, fluents: frozenset[str],
                  keyed: bool = False) -> tuple[str, ...]:
    """Linear in the number of values, where the textbook rule is quadratic: the
    fluent has some value here, at most one, and is false at every other. A
    ``keyed`` law leaves the last to absence: ``_keyed_inertia`` stops the
    inertia of the old value instead."""
    node = unique.checked.node
    y1, y2 = unique.distinct
    head, body = node.head.atom, next(c for c in node.body if isinstance(c, ast.Literal)
                                      and c.atom.name == node.head.atom.name)
    keys = [a.name for i, a in enumerate(head.args) if i != unique.position]
    narrowing = [c for c in node.body if isinstance(c, ast.Literal) and c is not body]
    key_narrowing = [c for c in narrowing if all(v.name in keys for v in ast.variables(c))]
    some = f"alc_unique({number}, ({', '.join(keys)},), {NOW})" if keys else f"alc_unique({number}, {NOW})"
    value = lambda y: [f"{sort}({y})" for sort in unique.sorts]
    held = _holds(ast.Literal(body.span, body.atom, False), NOW)
    conditions = _conditions(key_narrowing, NOW, fluents)
    false_elsewhere = _holds(ast.Literal(head.span, head, False), NOW)
    rules = (
        f"{some} :- {', '.join([held] + value(y1) + conditions)}.",
        f"-{false_elsewhere} :- {', '.join([some] + value(y2) + [f'not {false_elsewhere}'])}.",
        f":- {some}, #count {{ {y1} : {', '.join([held] + value(y1))} }} > 1.",
    )
    return (rules[0], rules[2]) if keyed else rules


@dataclass(frozen=True, slots=True)
class Framing:
    """How a domain is lowered when falsity is represented by absence. ``keyed``:
    the uniqueness laws (by their number among the state constraints) whose
    falsity atoms are left out, the inertia of an old value being stopped when
    another value is caused instead (``_keyed_inertia``)."""

    keyed: frozenset[int]


def framing(model: Model) -> Framing | None:
    """Whether a fluent literal `-f` may be read as "f does not hold" at every step
    after the first, and which uniqueness laws may be keyed; None where the
    textbook lowering must stay.

    In the textbook lowering a basic fluent is false at t by an atom `-holds(f, t)`
    that inertia or a law derives. Every state of an answer set is complete, so
    its falsity is also the absence of `holds(f, t)`: the program can do without
    the inertia of falsity and the atoms for falsity that only uniqueness derives
    (in the blocks world, half its atoms and most of its search). The two
    programs have the same answer sets unless a fluent's falsity could support
    itself: a state constraint whose head depends, through the state constraints
    of the same step, on a negated basic fluent that depends back on that head
    (`-f if -g.` with `-g if -f.`). The textbook program grounds such a loop in
    nothing; read as absence, it would be a new answer set. A domain with such a
    loop keeps the textbook lowering.

    A uniqueness law on f is keyed when nothing of the same step decides whether
    a value of f is caused: the state constraints that conclude f do not depend
    on f (the law itself narrows its variables by sorts only). Then "another
    value is caused" is known before inertia is, and stopping the old value's
    inertia with it keeps the answer sets (the old and the caused value cannot
    both have held the step before)."""
    sig = model.signature
    fluents = {p.name for p in sig.fluents()}
    basic = {p.name for p in sig.fluents() if p.kind != DEFINED}
    unique = {n: u for n, c in enumerate(model.constraints) if (u := uniqueness(c, sig.sorts))}
    depends: dict[str, set[str]] = {}
    negated = []
    for checked in model.constraints:
        head = checked.node.head.atom.name
        for condition in checked.node.body:
            if isinstance(condition, ast.Literal) and condition.atom.name in fluents:
                depends.setdefault(head, set()).add(condition.atom.name)
                if condition.negated and condition.atom.name in basic:
                    negated.append((head, condition.atom.name))
    reach = _reachable(depends)
    if any(head == name or head in reach.get(name, ()) for head, name in negated):
        return None
    keyed = set()
    for number, law in unique.items():
        concluding = [c for c in model.constraints
                      if not c.node.head.negated and c.node.head.atom.name == law.fluent]
        read = {name for c in concluding for condition in c.node.body
                if isinstance(condition, ast.Literal) and condition.atom.name in fluents
                for name in ({condition.atom.name} | reach.get(condition.atom.name, set()))}
        if law.fluent not in read:
            keyed.add(number)
    return Framing(frozenset(keyed))


def _reachable(depends: dict[str, set[str]]) -> dict[str, set[str]]:
    """For each name, every name it depends on, directly or not."""
    reach: dict[str, set[str]] = {}
    for start in depends:
        seen, todo = set(), list(depends[start])
        while todo:
            name = todo.pop()
            if name not in seen:
                seen.add(name)
                todo.extend(depends.get(name, ()))
        reach[start] = seen
    return reach


def _moved_rules(unique: Uniqueness, number: int, model: Model, fluents: frozenset[str],
                 absent: frozenset[str]) -> tuple[str, ...]:
    """For a keyed uniqueness law: `alc_moved(N, K, t)` when a value of the fluent
    within the law's sorts is caused at t for the keys K, by a causal law or a
    state constraint that concludes it."""
    rules = []
    for checked in model.causal_laws:
        law = checked.node
        if law.head.negated or law.head.atom.name != unique.fluent:
            continue
        body = [f"occurs({term_text(law.action)}, {BEFORE})"] + _conditions(law.body, BEFORE, fluents, absent)
        rules.append(_rule(_moved(unique, number, law.head.atom.args),
                           body + _scope(unique, law.head.atom.args, fluents) + [f"{NOW} > 0"],
                           _safe_guards(checked, law.body, absent, model.signature, (law.action,))))
    for checked in model.constraints:
        law = checked.node
        if law.head.negated or law.head.atom.name != unique.fluent:
            continue
        body = _conditions(law.body, NOW, fluents, absent)
        rules.append(_rule(_moved(unique, number, law.head.atom.args),
                           body + _scope(unique, law.head.atom.args, fluents) + [f"{NOW} > 0"],
                           _safe_guards(checked, law.body, absent, model.signature)))
    return tuple(rules)


def _keyed_inertia(model: Model, frame: Framing, out: Lowered) -> None:
    """The inertia of each fluent with keyed uniqueness laws, which the generic
    rule leaves out (`alc_keyed`): a value holds on unless a law makes it false
    or, within a law's sorts, another value is caused for its keys. The condition
    `not alc_moved(..) : scope` is a conditional literal over statics and sorts,
    which the grounder settles for each value."""
    sig = model.signature
    fluents = frozenset(p.name for p in sig.fluents())
    laws: dict[str, list[tuple[int, Uniqueness]]] = {}
    for number in sorted(frame.keyed):
        law = uniqueness(model.constraints[number], sig.sorts)
        laws.setdefault(law.fluent, []).append((number, law))
    for name, keyed in laws.items():
        predicate = sig.predicates[name]
        term, guards = _schema(predicate)
        args = tuple(ast.Variable(predicate.span, f"X{i}") for i in range(1, len(predicate.args) + 1))
        out.keyed.append(Block(None, f"{name} has keyed uniqueness laws: its own inertia",
                               (f"alc_keyed({term})" + (f" :- {', '.join(guards)}." if guards else "."),)))
        body = [f"holds({term}, {BEFORE})", f"not -holds({term}, {NOW})"]
        for number, law in keyed:
            body.append(f"not {_moved(law, number, args)} : {', '.join(_scope(law, args, fluents))}")
        # `;` between body elements: a conditional literal's condition runs to the next one.
        out.frame.append(Block(None, f"inertia of {name}", (f"holds({term}, {NOW}) :- {'; '.join(body + [f'{NOW} > 0'])}.",)))


def _moved(unique: Uniqueness, number: int, args) -> str:
    """`alc_moved` of a keyed law for the keys among ``args`` (the fluent's arguments)."""
    keys = [term_text(a) for i, a in enumerate(args) if i != unique.position]
    return f"alc_moved({number}, ({', '.join(keys)},), {NOW})" if keys else f"alc_moved({number}, {NOW})"


def _scope(unique: Uniqueness, args, fluents: frozenset[str]) -> list[str]:
    """The conditions under which a value, the fluent's arguments being ``args``,
    falls under a uniqueness law: its value sorts, and the law's narrowing of the
    keys (statics and sorts: see ``framing``)."""
    head = unique.checked.node.head.atom
    mapping = {a.name: args[i] for i, a in enumerate(head.args) if i != unique.position}
    narrowing = [c for c in unique.checked.node.body if isinstance(c, ast.Literal)
                 and c.atom.name != unique.fluent
                 and all(v.name in mapping for v in ast.variables(c))]
    value = [f"{sort}({term_text(args[unique.position])})" for sort in unique.sorts]
    return value + _conditions([_substitute(c, mapping) for c in narrowing], NOW, fluents)


def _substitute(literal: ast.Literal, mapping: dict[str, ast.Term]) -> ast.Literal:
    """The literal with the variables of ``mapping`` replaced by its terms."""
    def term(t):
        if isinstance(t, ast.Variable):
            return mapping.get(t.name, t)
        if isinstance(t, ast.BinaryOp):
            return ast.BinaryOp(t.span, t.op, term(t.left), term(t.right))
        return t
    atom = literal.atom
    return ast.Literal(literal.span, ast.Atom(atom.span, atom.name, tuple(term(a) for a in atom.args)),
                       literal.negated)


def history_facts(model: Model) -> list[tuple[Checked, str]]:
    """The scenario's records as ASP facts: initial facts are observations at 0."""
    facts = []
    for checked in model.initial:
        literal = checked.node.literal
        value = "false" if literal.negated else "true"
        facts.append((checked, f"obs({term_text(literal.atom)}, {value}, 0)."))
    for checked in model.observations:
        node = checked.node
        value = "true" if node.value else "false"
        facts.append((checked, f"obs({term_text(node.atom)}, {value}, {node.step})."))
    for checked in model.happenings:
        node = checked.node
        facts.append((checked, f"hpd({term_text(node.atom)}, {node.step})."))
    return facts


def instance_variables(node) -> list[str]:
    """The variables that name one ground instance of a default or CR rule."""
    return list(dict.fromkeys(v.name for part in (node.head, *node.body) for v in ast.variables(part)))


def _objects(document: ast.Document, model: Model) -> list[Block]:
    blocks = []
    for item in document.items:
        if isinstance(item, ast.ObjectDecl):
            names = [i.name for i in item.names if i.name in model.signature.constants]
            if names:
                blocks.append(Block(item.span, _quote(document.text, item.span),
                                    (f"{item.sort.name}({';'.join(names)}).",)))
    return blocks


def _statics(model: Model, document: ast.Document, fluents: frozenset[str]) -> list[Block]:
    """Static facts and rules written in this document."""
    blocks = []
    for checked in model.statics:
        node = checked.node
        if node.span.path == document.path:
            rule = _rule(_head_static(node.head), _conditions(node.body, None, fluents), checked.guards)
            blocks.append(_block(checked, document.text, rule))
    return blocks


def _block(checked: Checked, text: str, rule: str) -> Block:
    return Block(checked.node.span, _quote(text, checked.node.span), (rule,))


def _quote(text: str, span: ast.Span) -> str:
    """The statement's own text on one line, for the comment above its rules."""
    chunk = list(_lines(text)[span.line - 1:span.end_line])
    if not chunk:
        return ""
    if len(chunk) == 1:
        chunk = [chunk[0][span.column - 1:span.end_column - 1]]
    else:
        chunk[0] = chunk[0][span.column - 1:]
        chunk[-1] = chunk[-1][:span.end_column - 1]
    return " ".join(" ".join(chunk).split())


@lru_cache(maxsize=4)
def _lines(text: str) -> tuple[str, ...]:
    """A source's lines, split once per source rather than once per statement
    (which made lowering quadratic in the size of the file)."""
    return tuple(text.splitlines())


def _rule(head: str, body: list[str], guards: tuple[Guard, ...]) -> str:
    conditions = body + [f"{g.sort}({term_text(g.term)})" for g in guards]
    if not head:
        return f":- {', '.join(conditions)}."
    return f"{head} :- {', '.join(conditions)}." if conditions else f"{head}."


def _schema(predicate: Predicate) -> tuple[str, list[str]]:
    if not predicate.args:
        return predicate.name, []
    variables = [f"X{i}" for i in range(1, len(predicate.args) + 1)]
    guards = [f"{sort}({v})" for sort, v in zip(predicate.args, variables)]
    return f"{predicate.name}({', '.join(variables)})", guards


def _closed_statics(model: Model, path: str) -> set[str]:
    """Statics under the closed world assumption: those whose negation some rule of
    the file ``path`` consults (a negated body literal, an exception, a default's
    complement) and that no rule of any file concludes negatively. A static with a
    negative head, or with a default on it, is open: its negation holds only where
    it is stated."""
    statics = {p.name for p in model.signature.statics()}
    consulted, open_ = set(), set()
    groups = (model.statics, model.constraints, model.causal_laws, model.impossibles,
              model.goals, model.denials, model.cr_rules, model.defaults)
    for group in groups:
        for checked in group:
            node = checked.node
            here = node.span.path == path
            for condition in getattr(node, "body", ()):
                if here and isinstance(condition, ast.Literal) and condition.negated:
                    consulted.add(condition.atom.name)
            for literal in getattr(node, "unless", ()):
                if here:
                    consulted.add(literal.atom.name)
            head = getattr(node, "head", None)
            if isinstance(node, ast.Default):
                open_.add(head.atom.name)
            elif head is not None and head.negated and not isinstance(node, ast.CausalLaw):
                open_.add(head.atom.name)
    return (consulted - open_) & statics


def _instance(node) -> str:
    """The term naming one ground instance of a default or CR rule: its name
    over the variables of its head and body, in order of appearance."""
    names = instance_variables(node)
    return f"{node.name.name}({', '.join(names)})" if names else node.name.name


def _guards_over(guards: tuple[Guard, ...], names: set[str], inside: bool = True) -> tuple[Guard, ...]:
    """The guards whose variables all lie in ``names`` (or, with inside=False,
    those with a variable outside them)."""
    def within(guard: Guard) -> bool:
        return {v.name for v in ast.variables(guard.term)} <= names
    return tuple(g for g in guards if within(g) == inside)


def _complement(literal: ast.Literal, step: str | None, fluents: frozenset[str]) -> str:
    flipped = ast.Literal(literal.span, literal.atom, not literal.negated)
    return _conditions((flipped,), step, fluents)[0]


def _restorable(model: Model, document: ast.Document, out: Lowered, fluents: frozenset[str]) -> None:
    """Defaults, CR rules, preferences and denials written in this document.

    A default `d: h if b unless u.` becomes (textbook, ch. 5, and the paper's Sec. 3)
        alc_body(d(V)) :- b.                      alc_ab(d(V)) :- alc_body(d(V)), not -u.
        h :- alc_body(d(V)), not alc_ab(d(V)), not -h.
    plus the CR rule that may assume its conclusion false: {alc_appl(d(V))} :- alc_body(d(V)).
    and -h :- alc_appl(d(V)). A CR rule `r: h :+ b.` is {alc_appl(r(V))} :- b. h :- alc_appl(r(V)).
    Applications are minimised (cardinality(t)) or kept subset-minimal (subset(t)).
    On the initial state they sit in step(t) under t = 0, with the fluents at t.
    """
    text = document.text
    ours = lambda checked: checked.node.span.path == document.path
    for checked in filter(ours, model.denials):
        node = checked.node
        on_fluents = any(isinstance(c, ast.Literal) and c.atom.name in fluents for c in node.body)
        step = NOW if on_fluents else None
        absent = fluents if on_fluents else frozenset()  # as for goals: complete states
        rule = _rule("", _conditions(node.body, step, fluents, absent),
                     _safe_guards(checked, node.body, absent, model.signature)).lstrip()
        (out.denials if on_fluents else out.restore_static).append(_block(checked, text, rule))
    for checked in filter(ours, model.defaults + model.cr_rules):
        node = checked.node
        initial = node.initially
        step = NOW if initial else None
        at0 = [f"{NOW} = 0"] if initial else []
        instance = _instance(node)
        names = {v.name for part in (node.head, *node.body) for v in ast.variables(part)}
        inner = _guards_over(checked.guards, names)
        head = _holds(node.head, NOW) if initial else _conditions((node.head,), None, fluents)[0]
        complement = _complement(node.head, step, fluents)
        body = _conditions(node.body, step, fluents)
        rules = []
        if isinstance(node, ast.Default):
            applied = f"alc_body({instance})"
            rules.append(_rule(applied, body + at0, inner))
            for literal in node.unless:
                extra = _guards_over(checked.guards, names, inside=False)
                extra = tuple(g for g in extra if {v.name for v in ast.variables(g.term)}
                              <= names | {v.name for v in ast.variables(literal)})
                rules.append(_rule(f"alc_ab({instance})",
                                   [applied, f"not {_complement(literal, step, fluents)}"] + at0, extra))
            # On statics a known complement defeats the default for free (the textbook's
            # `not -h`). On the initial state awareness could pick any value that
            # contradicts it, so there the default holds unless its CR rule is
            # applied, at a cost: answer sets that keep the defaults are preferred.
            defeat = f"not {complement}" if not initial else f"not alc_appl({instance})"
            rules.append(f"{head} :- {applied}, not alc_ab({instance}), {defeat}"
                         + "".join(f", {c}" for c in at0) + ".")
            if initial:
                rules.append(f"alc_defaulted({term_text(node.head.atom)}) :- {applied}, not alc_ab({instance})"
                             + "".join(f", {c}" for c in at0) + ".")
            rules.append(f"{{ alc_appl({instance}) }} :- {applied}, not alc_ab({instance})"
                         + "".join(f", {c}" for c in at0) + ".")
            rules.append(f"{complement} :- alc_appl({instance})" + "".join(f", {c}" for c in at0) + ".")
        else:
            rules.append(_rule(f"{{ alc_appl({instance}) }}", body + at0, inner))
            rules.append(f"{head} :- alc_appl({instance})" + "".join(f", {c}" for c in at0) + ".")
            if initial:
                # Left to awareness the fluent would take either value for free, and
                # the rule would never restore anything: it is unknown unless assumed.
                rules.append(_rule(f"alc_defaulted({term_text(node.head.atom)})", body + at0, inner))
        target = out.restore_initial if initial else out.restore_static
        target.append(Block(node.span, _quote(text, node.span), tuple(rules)))
        domain = [f"{sort}({name})" for name, sorts in checked.sorts if name in names for sort in sorts]
        # One ground statement per instance: under t = 0, whether its atoms are in base or step(0).
        condition = ", ".join([f"alc_appl({instance})", f"{NOW} = 0"])
        out.minimize.append(Block(node.span, _quote(text, node.span),
                                  (f"#minimize {{ 1@1, {instance} : {condition} }}.",)))
        heuristic_condition = ", ".join(domain + [f"{NOW} = 0"])
        out.heuristics.append(Block(node.span, _quote(text, node.span),
                                    (f"#heuristic alc_appl({instance})"
                                     + (f" : {heuristic_condition}" if heuristic_condition else "")
                                     + ". [1, false]",)))
    defaults = {c.node.name.name: c.node for c in model.defaults}
    for checked in filter(ours, model.preferences):
        node = checked.node
        better, worse = defaults[node.preferred.name], defaults[node.over.name]
        initial = better.initially or worse.initially
        step = NOW if initial else None
        in_force = (f"not alc_appl({_instance(better)})" if better.initially
                    else f"not {_complement(better.head, None, fluents)}")
        body = [f"alc_body({_instance(worse)})", f"alc_body({_instance(better)})",
                f"not alc_ab({_instance(better)})", in_force]
        if initial:
            body.append(f"{NOW} = 0")
        rule = f"alc_ab({_instance(worse)}) :- {', '.join(body)}."
        target = out.restore_initial if initial else out.restore_static
        target.append(Block(node.span, _quote(text, node.span), (rule,)))


def _conditions(body, step: str | None, fluents: frozenset[str],
                defined: frozenset[str] = frozenset()) -> list[str]:
    """A fluent literal becomes holds/-holds at the step; statics and sorts stay
    atoms; comparisons stay as they are. A negated defined fluent in ``defined``
    becomes `not holds(...)`: its closed world makes the two equivalent, and the
    solver need not reach -holds through that rule."""
    out = []
    for condition in body:
        if isinstance(condition, ast.Comparison):
            out.append(f"{term_text(condition.left)} {condition.op} {term_text(condition.right)}")
        elif step is not None and condition.negated and condition.atom.name in defined:
            out.append(f"not holds({term_text(condition.atom)}, {step})")
        elif step is not None and condition.atom.name in fluents:
            out.append(_holds(condition, step))
        else:
            out.append(("-" if condition.negated else "") + term_text(condition.atom))
    return out


def _safe_guards(checked: Checked, body, absent: frozenset[str], sig, actions=()) -> tuple[Guard, ...]:
    """The checker's guards, and the sort guards that a negated fluent of
    ``absent`` no longer gives: `_conditions` writes that literal as
    `not holds(...)`, which binds nothing and narrows nothing, where the checker
    counted it as binding its variables to its argument sorts (D is a door in
    `has_location(R, D), -is_open(D)` only because of is_open)."""
    bound: dict[str, list[str]] = {}

    def bind(atom) -> None:
        predicate = sig.predicates.get(atom.name)
        sorts = predicate.args if predicate else (atom.name,) * len(atom.args)
        for sort, arg in zip(sorts, atom.args):
            if isinstance(arg, ast.Variable):
                bound.setdefault(arg.name, []).append(sort)

    for action in actions:
        bind(action)
    loose: list[str] = []
    for condition in body:
        if not isinstance(condition, ast.Literal):
            continue
        if condition.negated and condition.atom.name in absent:
            loose.extend(v.name for v in ast.variables(condition))
        else:
            bind(condition.atom)
    guarded = {(g.sort, g.term.name) for g in checked.guards if isinstance(g.term, ast.Variable)}
    sorts = dict(checked.sorts)
    extra = []
    for name in dict.fromkeys(loose):
        for sort in sorts.get(name, ()):
            if (sort, name) in guarded or any(sig.is_subsort(b, sort) for b in bound.get(name, ())):
                continue
            extra.append(Guard(sort, ast.Variable(checked.node.span, name)))
    return checked.guards + tuple(extra)


def _holds(literal: ast.Literal, step: str) -> str:
    return f"{'-' if literal.negated else ''}holds({term_text(literal.atom)}, {step})"


def _head_static(literal: ast.Literal) -> str:
    return ("-" if literal.negated else "") + term_text(literal.atom)


def term_text(term) -> str:
    """A term, atom or arithmetic expression in ASP syntax."""
    if isinstance(term, ast.Atom):
        if not term.args:
            return term.name
        return f"{term.name}({', '.join(term_text(a) for a in term.args)})"
    if isinstance(term, (ast.Variable, ast.Constant)):
        return term.name
    if isinstance(term, ast.Integer):
        return str(term.value)
    if isinstance(term, ast.BinaryOp):
        return f"({term_text(term.left)}{term.op}{term_text(term.right)})"
    raise TypeError(f"not a term: {term!r}")
