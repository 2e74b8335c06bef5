"""Checks on names, sorts and laws, and the inference of variable sorts.

From parsed documents (a domain, and optionally a scenario) to a ``Model``: the
signature, and every law with the sort of each of its variables and the sort
guards lowering must add to make its rule safe and well-sorted. Every problem is
reported; nothing is lowered from a model with errors.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

from alc import ast, intervals
from alc.declare import DOMAIN, RESERVED_NAMES, RESERVED_PREFIX, SCENARIO, Declarations
from alc.diagnostics import Diagnostics, suggest
from alc.limits import MAX_STEPS
from alc.signature import AGENT, BASIC, DEFINED, EXOGENOUS, INTEGERS, STATIC, Predicate, Signature

__all__ = ["Checked", "Guard", "Model", "check", "check_query", "RESERVED_NAMES", "RESERVED_PREFIX"]

# The deepest nesting of operations in a term (C138): the stages after the checks
# walk terms by recursion, a few of Python's frames a level.
MAX_TERM_DEPTH = 100
BEYOND_INTEGERS = f"beyond clingo's integers, which run from {INTEGERS.start} to {INTEGERS.stop - 1}"


@dataclass(frozen=True, slots=True)
class Guard:
    """``sort(term)`` added to a rule's body; ``term`` is a variable or arithmetic."""

    sort: str
    term: ast.Term


@dataclass(frozen=True, slots=True)
class Checked:
    """A law or scenario statement with what lowering needs beyond its syntax."""

    node: ast.Item
    role: str
    sorts: tuple[tuple[str, tuple[str, ...]], ...]
    guards: tuple[Guard, ...]


@dataclass
class Model:
    signature: Signature
    documents: list[ast.Document]
    statics: list[Checked] = field(default_factory=list)
    causal_laws: list[Checked] = field(default_factory=list)
    constraints: list[Checked] = field(default_factory=list)
    impossibles: list[Checked] = field(default_factory=list)
    denials: list[Checked] = field(default_factory=list)
    cr_rules: list[Checked] = field(default_factory=list)
    defaults: list[Checked] = field(default_factory=list)
    preferences: list[Checked] = field(default_factory=list)
    exceptions: list[Checked] = field(default_factory=list)
    initial: list[Checked] = field(default_factory=list)
    observations: list[Checked] = field(default_factory=list)
    happenings: list[Checked] = field(default_factory=list)
    goals: list[Checked] = field(default_factory=list)

    @property
    def domain(self) -> ast.Document:
        return self.documents[0]

    @property
    def has_scenario(self) -> bool:
        return len(self.documents) > 1

    @property
    def restoring(self) -> bool:
        """Whether the program has CR rules or defaults with theirs, and so is
        optimised (a plain default has no CR rule)."""
        return bool(self.cr_rules) or any(not c.node.plain for c in self.defaults)

    def current_step(self) -> int:
        """The step the history has reached: after its last happening, or at its
        last observation, whichever is later."""
        steps = [0]
        steps += [c.node.step + 1 for c in self.happenings]
        steps += [c.node.step for c in self.observations]
        return max(steps)


def check(domain: ast.Document, scenario: ast.Document | None,
          diagnostics: Diagnostics) -> Model:
    documents = [domain] + ([scenario] if scenario is not None else [])
    checker = _Checker(diagnostics)
    for document, role in zip(documents, (DOMAIN, SCENARIO)):
        checker.declare(document, role)
    checker.finish_signature()
    model = Model(checker.signature, documents)
    for document, role in zip(documents, (DOMAIN, SCENARIO)):
        checker.laws(document, role, model)
    return model


def check_laws(model: Model, laws: ast.Document, diagnostics: Diagnostics) -> None:
    """Check more statements of a domain file against a model already checked (its
    signature), adding its laws to it: what ``check`` of the declarations and these
    statements would report of them. For statements that declare nothing and whose
    checks read the signature alone: causal laws, state constraints, executability
    conditions, `false if` constraints, and the initial facts, history and goals
    that a domain file may not hold. The language server checks the statements an
    edit touched this way, without declaring the whole domain again."""
    checker = _Checker(diagnostics)
    checker.signature = model.signature
    for item in laws.items:
        checker.misplaced(item, DOMAIN)
    checker.laws(laws, DOMAIN, model)


def check_query(model: Model, literal: ast.Literal, diagnostics: Diagnostics) -> bool:
    """A queried literal: ground, and naming a declared fluent or static."""
    checker = _Checker(diagnostics)
    checker.signature = model.signature
    if not checker._ground(literal.atom, "a query"):
        return False
    before = len(diagnostics)
    predicate = checker._atom(literal.atom, "condition", _Scope(), binding=True)
    return predicate is not None and len(diagnostics) == before


def functional_law(item: ast.SignatureDecl) -> ast.StateConstraint:
    """The uniqueness law of a functional fluent, `basic f(s1, .., sn) : v.`:
    `-f(X1, .., Xn, Y2) if f(X1, .., Xn, Y1), Y1 != Y2.`, at the declaration's
    place; alc.lower adds that some value holds (``functional_fluents``)."""
    span = item.span
    keys = tuple(ast.Variable(span, f"X{i}") for i in range(1, len(item.args) + 1))
    atom = lambda value: ast.Atom(span, item.name.name, keys + (ast.Variable(span, value),))
    return ast.StateConstraint(span, ast.Literal(span, atom("Y2"), True),
                               (ast.Literal(span, atom("Y1"), False),
                                ast.Comparison(span, "!=", ast.Variable(span, "Y1"), ast.Variable(span, "Y2"))))


def functional_fluents(model: Model) -> list[ast.SignatureDecl]:
    """The domain's functional fluents, as declared (and accepted)."""
    return [item for item in model.domain.items if isinstance(item, ast.SignatureDecl)
            and item.value is not None and _declared(item, model.signature)]


def _declared(item: ast.SignatureDecl, sig: Signature) -> bool:
    """Whether the signature holds this declaration (not a duplicate's, C131)."""
    predicate = sig.predicates.get(item.name.name)
    return predicate is not None and predicate.span == item.name.span


def preference_chain(preferences: list[ast.Preference], start: str, end: str) -> list[str] | None:
    """The defaults from ``start`` down to ``end`` along ``prefer a over b``
    (``start`` first, ``end`` last), by a shortest chain; None if none leads there."""
    below: dict[str, list[str]] = {}
    for node in preferences:
        below.setdefault(node.preferred.name, []).append(node.over.name)
    came = {start: None}
    queue = [start]
    for name in queue:
        if name == end:
            chain = []
            while name is not None:
                chain.append(name)
                name = came[name]
            return chain[::-1]
        for lower in below.get(name, ()):
            if lower not in came:
                came[lower] = name
                queue.append(lower)
    return None


class _Checker(Declarations):
    """The laws and scenario statements, over the signature ``Declarations`` built."""

    # --- laws --------------------------------------------------------------

    def laws(self, document: ast.Document, role: str, model: Model) -> None:
        pending_preferences: list[ast.Preference] = []
        for item in document.items:
            item = ast.named_apart(item)
            if isinstance(getattr(item, "head", None), ast.Literal) and self._anonymous_head(item.head):
                continue
            if isinstance(item, ast.SignatureDecl):
                if item.value is not None and role == DOMAIN and _declared(item, self.signature):
                    self._state_constraint(functional_law(item), model, role)
            elif isinstance(item, ast.CausalLaw):
                self._causal_law(item, model, role)
            elif isinstance(item, ast.StateConstraint):
                self._state_constraint(item, model, role)
            elif isinstance(item, ast.Impossible):
                self._impossible(item, model, role)
            elif isinstance(item, ast.Constraint):
                self._denial(item, model, role)
            elif isinstance(item, (ast.CrRule, ast.Default)):
                self._restorable(item, model)
            elif isinstance(item, (ast.Preference, ast.DefaultException)):
                pending_preferences.append(item)
            elif role == SCENARIO and isinstance(item, ast.InitialFact):
                self._initial(item, model)
            elif role == SCENARIO and isinstance(item, ast.Observation):
                self._observation(item, model)
            elif role == SCENARIO and isinstance(item, ast.Happening):
                self._happening(item, model)
            elif role == SCENARIO and isinstance(item, ast.Goal):
                self._goal(item, model)
        for item in pending_preferences:
            if isinstance(item, ast.DefaultException):
                self._exception(item, model)
            else:
                self._preference(item, model)

    def _anonymous_head(self, head: ast.Literal) -> bool:
        """Whether the head of a law has `_` in it (C155, reported)."""
        found = [v for v in ast.variables(head) if ast.is_anonymous(v.name)]
        for variable in found:
            self.diagnostics.report("anonymous-variable-in-head", variable.span,
                                    "`_` stands for a variable that occurs nowhere else, so it has no place "
                                    "in a head: the law would conclude the head for every value",
                                    help="write a named variable, and say in the body which values it takes")
        return bool(found)

    def _no_fluent_laws_in_scenario(self, item, role: str) -> bool:
        if role == SCENARIO:
            self.diagnostics.report("misplaced-statement", item.span,
                                    "a scenario may hold static facts, but no causal laws, state constraints or executability conditions",
                                    help="move the law into the domain file")
            return False
        return True

    def _causal_law(self, item: ast.CausalLaw, model: Model, role: str) -> None:
        if not self._no_fluent_laws_in_scenario(item, role):
            return
        scope = _Scope()
        self._atom(item.action, "action", scope, binding=True)
        head = self._literal(item.head, "effect", scope, binding=False)
        if head is not None and head.kind != BASIC:
            what = "a static: statics cannot change" if head.kind == STATIC else f"a {head.kind} fluent"
            if head.is_fluent or head.kind == STATIC:
                self.diagnostics.report("causal-head-not-basic", item.head.span,
                                        f"the head of a causal law must be a basic fluent; `{head.name}` is {what}",
                                        help="make it a basic fluent, or write a state constraint" if head.kind == DEFINED else None)
        self._body(item.body, scope, refuse_naf="a causal law")
        model.causal_laws.append(self._finish(item, "causal", scope))

    def _state_constraint(self, item: ast.StateConstraint, model: Model, role: str) -> None:
        scope = _Scope()
        head = self._literal(item.head, "head", scope, binding=False)
        basic = head is not None and head.kind == BASIC
        kinds = self._body(item.body, scope, refuse_naf="a state constraint on a basic fluent" if basic else None)
        if head is None:
            return
        if head.kind == STATIC:
            fluent_uses = [span for kind, span in kinds if kind in (BASIC, DEFINED)]
            if fluent_uses:
                self.diagnostics.report("static-depends-on-fluent", item.head.span,
                                        f"`{head.name}` is a static, so it cannot depend on fluents",
                                        help="declare it as a defined fluent if it changes with the state")
                return
            model.statics.append(self._finish(item, "static", scope))
            return
        if not self._no_fluent_laws_in_scenario(item, role):
            return
        if head.kind == DEFINED and item.head.negated:
            self.diagnostics.report("negated-defined-head", item.head.span,
                                    f"`{head.name}` is a defined fluent: it is false unless a law makes it true, so its negation is never a head",
                                    help="state when it holds, not when it does not")
            return
        model.constraints.append(self._finish(item, "constraint", scope))

    def _impossible(self, item: ast.Impossible, model: Model, role: str) -> None:
        if not self._no_fluent_laws_in_scenario(item, role):
            return
        scope = _Scope()
        for atom in item.actions:  # lowered as `:- occurs(a1, I), ..., body.`: every action binds
            self._atom(atom, "action", scope, binding=True)
        self._body(item.body, scope)
        model.impossibles.append(self._finish(item, "impossible", scope))

    def _denial(self, item: ast.Constraint, model: Model, role: str) -> None:
        if not self._no_fluent_laws_in_scenario(item, role):
            return
        scope = _Scope()
        self._body(item.body, scope)
        model.denials.append(self._finish(item, "denial", scope))

    def _restorable(self, item, model: Model) -> None:
        """A CR rule or a default: a name, a head that is a static or (initially)
        a basic fluent, a body, and for defaults the exceptions."""
        kind = "default" if isinstance(item, ast.Default) else "CR rule"
        code = "invalid-default-head" if isinstance(item, ast.Default) else "invalid-cr-head"
        if item.name.name in self.rule_names:
            self.diagnostics.report("duplicate-declaration", item.name.span,
                                    f"the rule name `{item.name.name}` is already used at {self.rule_names[item.name.name]}")
            return
        self.rule_names[item.name.name] = item.name.span
        if not self._allowed(item.name) or not self._rule_params(item, kind):
            return
        scope = _Scope()
        head = self._literal(item.head, "head", scope, binding=False)
        kinds = self._body(item.body, scope)
        for literal in getattr(item, "unless", ()):
            self._literal(literal, "body", scope, binding=False)
        if head is None:
            return
        if getattr(item, "plain", False) and item.initially:
            self.diagnostics.report(
                "plain-initial-default", item.span,
                "a plain default cannot be about the initial state: awareness gives every fluent it "
                "leaves open a value at no cost, and one that contradicts the default would defeat it",
                help="drop `plain`: a default about the initial state keeps its CR rule, so that the "
                     "answer sets that keep it are preferred")
            return
        if head.kind == STATIC and item.initially:
            self.diagnostics.report(code, item.head.span,
                                    f"`{head.name}` is a static: it has no initial state; drop `initially`")
            return
        if head.is_fluent and (head.kind != BASIC or not item.initially):
            why = ("defined fluents follow from the state constraints" if head.kind == DEFINED
                   else f"a {kind} about a fluent concerns the initial state: write `{item.name.name}: initially ...`")
            self.diagnostics.report(code, item.head.span,
                                    f"the head of a {kind} must be a static or, with `initially`, a basic fluent; {why}")
            return
        if head.kind == STATIC and any(k in (BASIC, DEFINED) for k, _ in kinds):
            self.diagnostics.report("static-depends-on-fluent", item.head.span,
                                    f"`{head.name}` is a static, so it cannot depend on fluents")
            return
        checked = self._finish(item, "default" if kind == "default" else "cr", scope)
        (model.defaults if kind == "default" else model.cr_rules).append(checked)

    def _rule_params(self, item, kind: str) -> bool:
        """A rule named `d(X, Y)`: its arguments are its instances' variables, each
        once, in any order (C156 where not)."""
        if not item.params:
            return True
        wanted = ast.instance_variables(replace(item, params=()))
        names = [p.name for p in item.params if isinstance(p, ast.Variable) and not ast.is_anonymous(p.name)]
        if len(names) == len(item.params) and len(set(names)) == len(names) and set(names) == set(wanted):
            return True
        listed = ", ".join(wanted)
        self.diagnostics.report(
            "rule-parameters", item.name.span,
            f"the arguments of a {kind}'s name are the variables of its head and body, each once: "
            + (f"here {listed}" if wanted else "it has none"),
            help=f"write `{item.name.name}({listed})`, in any order" if wanted else f"write `{item.name.name}`")
        return False

    def _preference(self, item: ast.Preference, model: Model) -> None:
        names = {c.node.name.name for c in model.defaults}
        for ident in (item.preferred, item.over):
            if ident.name not in names:
                self.diagnostics.report("undeclared-default", ident.span,
                                        f"`{ident.name}` is not the name of a default",
                                        help=suggest(ident.name, names))
                return
        if item.preferred.name == item.over.name:
            self.diagnostics.report("undeclared-default", item.over.span,
                                    "a default cannot be preferred over itself")
            return
        # Preferences are transitive (alc.lower.preference_closure): one that closes
        # a cycle would prefer a default over itself.
        chain = preference_chain([c.node for c in model.preferences], item.over.name, item.preferred.name)
        if chain is not None:
            path = " over ".join([item.preferred.name] + chain)
            self.diagnostics.report("preference-cycle", item.span,
                                    f"this preference closes a cycle: {path}",
                                    help="preferences are transitive: drop one of the cycle's")
            return
        model.preferences.append(Checked(item, "preference", (), ()))

    def _exception(self, item: ast.DefaultException, model: Model) -> None:
        """`except d(t1, .., tn) if body.`: d is a default of either file, and the
        terms are one per variable of its instances, each of that variable's sorts.
        The body is as the default's: statics, sorts and comparisons, and for a
        default about the initial state fluents too, read at step 0."""
        defaults = {c.node.name.name: c for c in model.defaults}
        instance = item.instance
        found = defaults.get(instance.name)
        if found is None:
            self.diagnostics.report("undeclared-default", instance.span,
                                    f"`{instance.name}` is not the name of a default",
                                    help=suggest(instance.name, defaults))
            return
        names = ast.instance_variables(found.node)
        written = "(" + ", ".join(names) + ")" if names else ""
        if len(instance.args) != len(names):
            self.diagnostics.report("wrong-arity", instance.span,
                                    f"the instances of `{instance.name}` are named by {len(names)} term(s), "
                                    f"its variables in order: `{instance.name}{written}`")
            return
        sorts = dict(found.sorts)
        scope = _Scope()
        for term, name in zip(instance.args, names):
            for sort in sorts.get(name, (None,)):
                self._term(term, sort, scope, binding=False)
        kinds = self._body(item.body, scope)
        if not found.node.initially and any(k in (BASIC, DEFINED) for k, _ in kinds):
            self.diagnostics.report("static-depends-on-fluent", item.span,
                                    f"`{instance.name}` is a default about a static, so its exceptions cannot "
                                    "depend on fluents")
            return
        model.exceptions.append(self._finish(item, "exception", scope))

    def _initial(self, item: ast.InitialFact, model: Model) -> None:
        scope = _Scope()
        if self._ground(item.literal.atom, "an initial fact"):
            self._atom(item.literal.atom, "fluent", scope, binding=True)
            model.initial.append(self._finish(item, "initial", scope))

    def _step(self, item) -> None:
        if self._integer(item.step, item.span, "the step") and item.step > MAX_STEPS:
            self.diagnostics.report("step-limit", item.span,
                                    f"step {item.step} is beyond the {MAX_STEPS} steps a history may run to",
                                    help="every step up to it is grounded: record the history from a later "
                                         "initial state instead")

    def _observation(self, item: ast.Observation, model: Model) -> None:
        scope = _Scope()
        self._step(item)
        if self._ground(item.atom, "an observation"):
            self._atom(item.atom, "fluent", scope, binding=True)
            model.observations.append(self._finish(item, "observation", scope))

    def _happening(self, item: ast.Happening, model: Model) -> None:
        scope = _Scope()
        self._step(item)
        if self._ground(item.atom, "a happening"):
            self._atom(item.atom, "action", scope, binding=True)
            model.happenings.append(self._finish(item, "happening", scope))

    def _goal(self, item: ast.Goal, model: Model) -> None:
        scope = _Scope()
        self._body(item.body, scope)
        model.goals.append(self._finish(item, "goal", scope))

    def _ground(self, atom: ast.Atom, what: str) -> bool:
        found = ast.variables(atom)
        for variable in found:
            name = ast.shown(variable.name)
            self.diagnostics.report("non-ground", variable.span,
                                    f"{what} names objects, not variables: `{name}` is a variable",
                                    help=f"write an object constant such as `{name.lower()}`" if name != "_" else
                                    "write an object constant")
        return not found

    # --- atoms and terms ---------------------------------------------------

    def _body(self, body, scope: "_Scope", refuse_naf: str | None = None) -> list[tuple[str, ast.Span]]:
        """The kinds of the body's literals, with their spans. ``refuse_naf``: the
        statement `not` may not stand in (C153), in words."""
        kinds = []
        for condition in body:
            if isinstance(condition, ast.Comparison):
                self._term(condition.left, None, scope)
                self._term(condition.right, None, scope)
                continue
            if isinstance(condition, ast.Naf):
                predicate = self._naf(condition.literal, scope)
                if refuse_naf is not None and predicate is not None and predicate.is_fluent:
                    self._refuse_naf(condition, refuse_naf)
            else:
                predicate = self._literal(condition, "body", scope, binding=True)
            if predicate is not None:
                kinds.append((predicate.kind, condition.span))
        return kinds

    def _refuse_naf(self, condition: ast.Naf, where: str) -> None:
        literal = condition.literal
        complement = ast.Literal(literal.span, literal.atom, not literal.negated)
        self.diagnostics.report(
            "misplaced-default-negation", condition.span,
            f"`not` on a fluent cannot stand in {where}: AL reads its conditions monotonically, "
            "and a fluent that holds by the absence of another could undo inertia",
            help=f"every state is complete, so write the complement, `{_literal_text(complement)}`")

    def _naf(self, literal: ast.Literal, scope: "_Scope"):
        """The literal under `not`: it binds no variable (the rule's guards give
        each its sort)."""
        if literal.atom.name in self.signature.sorts:
            return self._sort_condition(literal, scope, binding=False)
        return self._atom(literal.atom, "condition", scope, binding=False)

    def _sort_condition(self, literal: ast.Literal, scope: "_Scope", binding: bool):
        """A sort as a condition, `s(X)`: one argument, no `-`."""
        name = literal.atom.name
        if literal.negated or len(literal.atom.args) != 1:
            self.diagnostics.report("wrong-arity", literal.span,
                                    f"the sort `{name}` stands in a body as `{name}(X)`, with one argument and no `-`")
            return None
        self._term(literal.atom.args[0], name, scope, binding=binding)
        return Predicate(name, "sort", (name,), self.signature.sorts[name].span)

    def _literal(self, literal: ast.Literal, place: str, scope: "_Scope", binding: bool):
        sig = self.signature
        name = literal.atom.name
        if place == "body" and name in sig.sorts:
            return self._sort_condition(literal, scope, binding=True)
        if place in ("head", "effect") and name in sig.sorts:
            self.diagnostics.report("misplaced-statement", literal.span,
                                    f"`{name}` is a sort; objects are declared in the `objects` section",
                                    help=f"write `objects` then `x : {name}.`")
            return None
        return self._atom(literal.atom, place if place in ("head", "effect") else "condition", scope, binding)

    def _atom(self, atom: ast.Atom, expected: str, scope: "_Scope", binding: bool):
        """Resolve a name used as an action, fluent, or condition (fluent or static)."""
        sig = self.signature
        predicate = sig.predicates.get(atom.name)
        if predicate is None:
            self._undeclared(atom, expected)
            scope.excuse(atom)
            for arg in atom.args:
                self._term(arg, None, scope)
            return None
        if expected == "action" and not predicate.is_action:
            self.diagnostics.report("not-an-action", atom.span,
                                    f"`{atom.name}` is a {_kind_words(predicate)}, not an action")
        elif expected in ("head", "effect") and predicate.is_action:
            self.diagnostics.report("misplaced-action", atom.span,
                                    f"`{atom.name}` is an action; a law's head is a fluent or static literal",
                                    help="to state an effect, write `action causes literal`")
        elif expected == "fluent" and not predicate.is_fluent:
            self.diagnostics.report("not-a-fluent", atom.span,
                                    f"`{atom.name}` is {'an' if predicate.is_action else 'a'} {_kind_words(predicate)}; only fluents are observed or hold initially")
        elif expected == "condition" and predicate.is_action:
            self.diagnostics.report("misplaced-action", atom.span,
                                    f"`{atom.name}` is an action; conditions are fluent or static literals",
                                    help="actions go before `causes`, or after `impossible`")
        if len(atom.args) != len(predicate.args):
            self.diagnostics.report("wrong-arity", atom.span,
                                    f"`{atom.name}` takes {len(predicate.args)} argument(s), "
                                    f"here it has {len(atom.args)}: {_signature_text(predicate)}")
            scope.excuse(atom)
            for arg in atom.args:
                self._term(arg, None, scope)
            return predicate
        for arg, sort in zip(atom.args, predicate.args):
            self._term(arg, sort, scope, binding=binding)
        return predicate

    def _undeclared(self, atom: ast.Atom, expected: str) -> None:
        sig = self.signature
        if expected == "effect":  # the effect of a causal law can only be a fluent
            expected = "fluent"
        pool = {"action": [p.name for p in sig.actions()],
                "fluent": [p.name for p in sig.fluents()]}.get(expected, list(sig.predicates))
        code = {"action": "undeclared-action", "fluent": "undeclared-fluent"}.get(expected, "undeclared-predicate")
        what = {"action": "an action", "fluent": "a fluent"}.get(expected, "a fluent or static")
        if atom.name in sig.constants:
            message = f"`{atom.name}` is an object of sort `{sig.constants[atom.name].sort}`, not {what}"
        else:
            message = f"`{atom.name}` is not declared as {what}"
        self.diagnostics.report(code, atom.span, message, help=suggest(atom.name, pool))

    def _term(self, term: ast.Term, sort: str | None, scope: "_Scope", binding: bool = False) -> None:
        sig = self.signature
        if isinstance(term, ast.FunctionTerm):
            self.diagnostics.report(
                "function-term", term.span,
                f"`{term.name}(..)` is a term with a function symbol: in AL an argument is an object, "
                "an integer or a variable of the argument's sort, and no sort has terms for members",
                help="declare objects of a sort for what the term names, or a static or fluent of its own "
                     "(docs/language.md, \"terms with function symbols\")")
            scope.seen_all(term)
            return
        if isinstance(term, ast.Variable):
            if sort is not None:
                scope.add(term, sort, binding)
            else:
                scope.seen(term)
        elif isinstance(term, ast.Constant):
            constant = sig.constants.get(term.name)
            if constant is None:
                lookalike = term.name[:1].upper() + term.name[1:]
                hint = suggest(term.name, sig.constants)
                if hint is None and len(term.name) <= 3:
                    hint = f"variables start with an upper-case letter: did you mean `{lookalike}`?"
                self.diagnostics.report("undeclared-constant", term.span,
                                        f"`{term.name}` is not a declared object", help=hint)
            elif sort is not None and not sig.is_subsort(constant.sort, sort):
                self.diagnostics.report("wrong-sort", term.span,
                                        f"`{term.name}` is a `{constant.sort}`, but this argument is a `{sort}`",
                                        help=suggest(term.name, [c for c in sig.members(sort) if isinstance(c, str)]))
        elif isinstance(term, ast.Integer):
            # An integer sort with no members is reported where it is declared
            # (C133, C136, C137), not at each use.
            if self._integer(term.value, term.span) and sort is not None and \
                    term.value not in sig.members(sort) and \
                    (sig.members(sort) or not sig.is_integer_sort(sort)):
                self.diagnostics.report("wrong-sort", term.span,
                                        f"{term.value} is not a `{sort}`")
        elif isinstance(term, ast.OPERATIONS):
            if ast.depth(term) > MAX_TERM_DEPTH:
                # Each later stage walks a term by recursion: bounded here, once.
                self.diagnostics.report("deep-term", term.span,
                                        f"this term nests its operations more than {MAX_TERM_DEPTH} deep",
                                        help="split it, with a static or a defined fluent for a part of it")
                scope.seen_all(term)
                return
            scope.terms.append(term)
            if sort is not None and not sig.is_integer_sort(sort):
                self.diagnostics.report("arithmetic-on-symbols", term.span,
                                        f"arithmetic gives an integer, but this argument is a `{sort}`")
            for side in ast.operands(term):
                self._arith(side, scope)
            if sort is not None:
                scope.compound.append(Guard(sort, term))

    def _arith(self, term: ast.Term, scope: "_Scope") -> None:
        if isinstance(term, ast.Constant):
            self.diagnostics.report("arithmetic-on-symbols", term.span,
                                    f"`{term.name}` is a symbol; arithmetic needs integers")
        elif isinstance(term, ast.OPERATIONS):
            for side in ast.operands(term):
                self._arith(side, scope)
        elif isinstance(term, ast.Variable):
            scope.seen(term)  # a variable only inside arithmetic has no sort: C112, not an unsafe rule
            scope.arithmetic.append(term)
        elif isinstance(term, ast.Integer):
            self._integer(term.value, term.span)

    def _integer(self, value: int, span: ast.Span, what: str = "this integer") -> bool:
        """Whether clingo can hold ``value``; C136 where it cannot."""
        if value in INTEGERS:
            return True
        self.diagnostics.report("integer-out-of-range", span, f"{what} is {BEYOND_INTEGERS}")
        return False

    def _finish(self, item, role: str, scope: "_Scope") -> Checked:
        sig = self.signature
        sorts: dict[str, tuple[str, ...]] = {}
        guards: list[Guard] = []
        for name in scope.order:
            uses = scope.uses.get(name, [])
            if not uses:
                if name in scope.excused:  # its atom is already reported: do not cascade
                    continue
                self.diagnostics.report("uninferable-variable", scope.first[name].span,
                                        f"the sort of `{ast.shown(name)}` cannot be inferred: it is not an argument of any static, fluent or action",
                                        help="write a named variable that also stands in a literal" if ast.is_anonymous(name) else
                                        f"add a sort condition such as `{next(iter(sorted(sig.sorts)), 'sort')}({name})`")
                continue
            declared = frozenset(sort for sort, _, _ in uses if sort in sig.sorts)
            if not declared:
                continue
            if not sig.compatible(declared):
                first = scope.first[name]
                listed = ", ".join(f"`{s}`" for s in sorted(declared))
                self.diagnostics.report("conflicting-variable-sorts", first.span,
                                        f"`{ast.shown(name)}` is used as {listed}, and nothing belongs to all of them",
                                        help="use a separate variable for each")
                continue
            minimal = sig.minimal(declared)
            sorts[name] = minimal
            bound_by = [sort for sort, binding, _ in uses if binding and sort in sig.sorts]
            for sort in minimal:
                if not any(sig.is_subsort(b, sort) for b in bound_by):
                    guards.append(Guard(sort, scope.first[name]))
        for variable in scope.arithmetic:
            if variable.name in sorts and not all(sig.is_integer_sort(s) for s in sorts[variable.name]):
                self.diagnostics.report("arithmetic-on-symbols", variable.span,
                                        f"`{variable.name}` is a `{'/'.join(sorts[variable.name])}`; arithmetic needs integers")
        guards.extend(scope.compound)
        if scope.terms:
            self._overflow(scope.terms, sorts)
        return Checked(_complemented(item, sig), role, tuple(sorted(sorts.items())), tuple(guards))

    def _overflow(self, terms: list[ast.BinaryOp], sorts: dict[str, tuple[str, ...]]) -> None:
        """C139 at each operation whose value can leave clingo's 32-bit integers,
        which wrap silently: interval arithmetic over the bounds of the variables'
        range sorts (a variable of no integer sort, reported elsewhere, bounds
        nothing)."""
        bounds = {name: self._bounds(found) for name, found in sorts.items()}
        for term in terms:
            values: dict[int, tuple[int, int] | None] = {}
            waiting = [(term, False)]
            while waiting:   # in post-order, with a stack: terms may nest 100 deep (C138)
                node, ready = waiting.pop()
                if isinstance(node, ast.OPERATIONS) and not ready:
                    waiting += [(node, True)] + [(side, False) for side in reversed(ast.operands(node))]
                    continue
                if isinstance(node, ast.Integer):   # one beyond them is C136 already
                    values[id(node)] = (node.value, node.value) if node.value in INTEGERS else None
                elif isinstance(node, ast.Variable):
                    values[id(node)] = bounds.get(node.name)
                elif isinstance(node, ast.OPERATIONS):
                    sides = [values[id(side)] for side in ast.operands(node)]
                    op = node.op if isinstance(node, ast.BinaryOp) else "||"
                    if op in ("/", "\\") and sides[1] == (0, 0):
                        self.diagnostics.report(
                            "division-by-zero", node.right.span,
                            "this divides by 0, which leaves the operation undefined at every instance",
                            help="clingo drops each instance of a rule where a division by 0 stands")
                        break
                    if op in ("/", "\\") and None not in sides and intervals.faults(*sides):
                        self.diagnostics.report(
                            "integer-overflow", node.span,
                            f"this operation can divide {INTEGERS.start} by -1, whose quotient is "
                            f"{BEYOND_INTEGERS}: clingo would stop with an arithmetic fault",
                            help="narrow the range sorts of its variables, or change the arithmetic")
                        break
                    values[id(node)] = None if None in sides else intervals.bounds(op, *sides)
                    found = values[id(node)]
                    if found is not None and (found[0] not in INTEGERS or found[1] not in INTEGERS):
                        low, high = found
                        self.diagnostics.report(
                            "integer-overflow", node.span,
                            f"this operation can reach {high if high not in INTEGERS else low}, {BEYOND_INTEGERS}: "
                            "clingo would wrap it around without a word",
                            help="narrow the range sorts of its variables, or change the arithmetic")
                        break
                else:
                    values[id(node)] = None

    def _bounds(self, found: tuple[str, ...]) -> tuple[int, int] | None:
        """The least and greatest integers a variable of these sorts may be."""
        sig = self.signature
        low, high = None, None
        for sort in found:
            ranges = [sig.sorts[s].range for s in sig.descendants(sort)
                      if s in sig.sorts and sig.sorts[s].range is not None]
            if not ranges or not sig.is_integer_sort(sort):
                continue
            this = (min(r[0] for r in ranges), max(r[1] for r in ranges))
            # A variable of several sorts is in each: the narrowest bounds hold.
            low = this[0] if low is None else max(low, this[0])
            high = this[1] if high is None else min(high, this[1])
        return None if low is None or low > high else (low, high)


def _complemented(item, sig: Signature):
    """The statement with each `not l` on a fluent replaced by l's complement:
    every state is complete (awareness at step 0, inertia and the closed world of
    defined fluents after it), so the two hold in the same states, and the stages
    after the checks see a literal, as AL writes one. `not` on a static or a sort
    stays: a static may be neither true nor false."""
    body = getattr(item, "body", None)
    if not body or not any(isinstance(c, ast.Naf) for c in body):
        return item

    def rewrite(condition):
        if not isinstance(condition, ast.Naf):
            return condition
        literal = condition.literal
        predicate = sig.predicates.get(literal.atom.name)
        if predicate is None or not predicate.is_fluent:
            return condition
        return ast.Literal(condition.span, literal.atom, not literal.negated)
    return replace(item, body=tuple(rewrite(c) for c in body))


class _Scope:
    """The variables of one statement: where each is used, and with what sort."""

    def __init__(self):
        self.order: list[str] = []
        self.first: dict[str, ast.Variable] = {}
        self.uses: dict[str, list[tuple[str, bool, ast.Variable]]] = {}
        self.arithmetic: list[ast.Variable] = []
        self.compound: list[Guard] = []
        self.terms: list[ast.BinaryOp] = []   # arithmetic, outermost operations
        self.excused: set[str] = set()

    def excuse(self, atom: ast.Atom) -> None:
        """The variables of an atom already reported (undeclared, wrong arity)."""
        self.excused.update(v.name for v in ast.variables(atom))

    def seen_all(self, term: ast.Term) -> None:
        """The variables of a term reported already, none to report again."""
        for variable in ast.variables(term):
            self.seen(variable)
        self.excused.update(v.name for v in ast.variables(term))

    def seen(self, variable: ast.Variable) -> None:
        if variable.name not in self.first:
            self.order.append(variable.name)
            self.first[variable.name] = variable

    def add(self, variable: ast.Variable, sort: str, binding: bool) -> None:
        self.seen(variable)
        self.uses.setdefault(variable.name, []).append((sort, binding, variable))


def _literal_text(literal: ast.Literal) -> str:
    from alc.lower import literal_text   # lowering imports the checks
    return literal_text(literal)


def _kind_words(predicate: Predicate) -> str:
    return {STATIC: "static", BASIC: "basic fluent", DEFINED: "defined fluent",
            AGENT: "agent action", EXOGENOUS: "exogenous action"}.get(predicate.kind, predicate.kind)


def _signature_text(predicate: Predicate) -> str:
    return f"{predicate.name}({', '.join(predicate.args)})" if predicate.args else predicate.name
