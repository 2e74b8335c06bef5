"""Belief schemas: the random variables of each action's belief, and their calibration.

For every action, the schema lists the lifted relevant fluents (alc/relevance.py)
as families of random variables:

- a basic fluent that a uniqueness state constraint makes functional in its last
  argument, ``-f(X.., Y2) if f(X.., Y1), s(Y1), s(Y2), Y1 != Y2``, is one
  *categorical* variable per ground key ``f(x..)``, over the members of the
  constraint's value sort ``s`` (the declared sort when nothing narrows it) plus
  ``none``, for "none of the relevant values". A fluent with several such
  constraints (has_location over places, over rooms, over floors) has one
  categorical family per constraint, listed from the largest value sort down; a
  ground atom belongs to the first family whose key and value sorts it fits;
- every other basic fluent is a *Bernoulli* variable per ground atom;
- defined fluents are *derived*: a function of the basic ones, never a random
  variable of their own, so evidence is not counted twice.

The schema also gives the action's expected outcome (the literals its causal
laws cause, with their conditions), the probability that the action has that
outcome, and each family's observation model, p(observed | true) and
p(observed | false). The defaults below are overridden by a calibration file
(JSON, or TOML on Python 3.11+); see docs/runtime.md.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass, field, replace
from pathlib import Path

from alc import ast
from alc.check import Model
from alc.datafile import decode, toml_module
from alc.diagnostics import Diagnostics, suggest
from alc.lower import term_text
from alc.relevance import CHANGED, PART, RELEVANT_FLUENT, RELEVANT_OBJECT, lifted_relevance
from alc.signature import BASIC

P_TRUE, P_FALSE, P_SUCCESS, PRIOR = ("p_observed_if_true", "p_observed_if_false", "p_success",
                                     "prior_confidence")
THRESHOLD = "commit_threshold"
FLUENT_KEYS = (P_TRUE, P_FALSE, PRIOR)
ACTION_KEYS = (P_SUCCESS,)
DEFAULT_KEYS = (P_TRUE, P_FALSE, P_SUCCESS, PRIOR)
CALIBRATION_SUFFIXES = (".calibration.json", ".calibration.toml")


@dataclass(frozen=True, slots=True)
class Calibration:
    """Parameters of the belief: defaults, and overrides by fluent and by action."""

    defaults: dict = field(default_factory=lambda: {P_TRUE: 0.9, P_FALSE: 0.1, P_SUCCESS: 0.8,
                                                    PRIOR: 0.95})
    commit_threshold: float = 0.85
    fluents: dict = field(default_factory=dict)
    actions: dict = field(default_factory=dict)
    path: str | None = None
    sha256: str | None = None

    def fluent(self, name: str, key: str) -> float:
        return self.fluents.get(name, {}).get(key, self.defaults[key])

    def action(self, name: str, key: str) -> float:
        return self.actions.get(name, {}).get(key, self.defaults[key])

    def to_json(self) -> dict:
        source = {"path": self.path, "sha256": self.sha256} if self.path else None
        return {"source": source, THRESHOLD: self.commit_threshold, "defaults": dict(self.defaults),
                "fluents": self.fluents, "actions": self.actions}


DEFAULT = Calibration()


def find_calibration(domain_path: str | Path) -> Path | None:
    """``<domain>.calibration.json`` (or ``.toml``) next to the domain file, if present."""
    path = Path(domain_path)
    for suffix in CALIBRATION_SUFFIXES:
        candidate = path.with_name(path.stem + suffix)
        if candidate.is_file():
            return candidate
    return None


def read_calibration(path: str | Path, model: Model,
                     diagnostics: Diagnostics) -> tuple[Calibration | None, str | None]:
    """The calibration in ``path`` checked against the domain, and the file's text;
    every problem found is reported (R101, R102) and gives None."""
    path = str(path)
    start = ast.Span(path, 1, 1, 1, 2)
    try:
        text = Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as error:
        diagnostics.report("invalid-calibration", start, f"cannot read the calibration file: {error}")
        return None, None
    data = _decode(path, text, diagnostics)
    if data is None:
        return None, text
    reported = len(diagnostics)
    calibration = _calibration(data, path, text, model, diagnostics)
    if len(diagnostics) > reported:
        return None, text
    digest = hashlib.sha256(text.encode("utf-8")).hexdigest()
    return replace(calibration, path=Path(path).name, sha256=digest), text


def _decode(path: str, text: str, diagnostics: Diagnostics):
    toml = path.endswith(".toml")
    if toml:
        try:
            toml_module()
        except ImportError:
            diagnostics.report("invalid-calibration", ast.Span(path, 1, 1, 1, 2),
                               "reading TOML needs Python 3.11 or later", help="write the calibration as JSON")
            return None
    data, problem = decode(text, toml)
    if problem is not None:
        span = ast.Span(path, problem.line, problem.column, problem.line, problem.column + 1)
        diagnostics.report("invalid-calibration", span, problem.message)
        return None
    if not isinstance(data, dict):
        diagnostics.report("invalid-calibration", ast.Span(path, 1, 1, 1, 2),
                           "a calibration is an object with the keys `commit_threshold`, "
                           "`defaults`, `fluents` and `actions`")
        return None
    return data


def _calibration(data: dict, path: str, text: str, model: Model, diagnostics: Diagnostics) -> Calibration:
    sig = model.signature

    def problem(key: str, message: str, help: str | None = None, name: str = "invalid-calibration"):
        diagnostics.report(name, _locate(path, text, key), message, help=help)

    def numbers(table, allowed, where: str) -> dict:
        if not isinstance(table, dict):
            problem(where, f"`{where}` must be a table of parameters")
            return {}
        out = {}
        for key, value in table.items():
            if key not in allowed:
                problem(key, f"`{key}` is not a parameter of `{where}`",
                        help=suggest(key, allowed) or f"the parameters are {', '.join(allowed)}")
            elif isinstance(value, bool) or not isinstance(value, (int, float)) or not 0 < value < 1:
                problem(key, f"`{key}` must be a probability strictly between 0 and 1, not {value!r}",
                        name="probability-out-of-range")
            else:
                out[key] = float(value)
        return out

    def named(section: str, names: list[str], allowed) -> dict:
        table = data.get(section, {})
        if not isinstance(table, dict):
            problem(section, f"`{section}` must be a table keyed by name")
            return {}
        out = {}
        for name, entry in sorted(table.items()):
            if name not in names:
                problem(name, f"`{name}` is not a{'n action' if section == 'actions' else ' basic fluent'} of the domain",
                        help=suggest(name, names))
            else:
                out[name] = numbers(entry, allowed, f"{section}.{name}")
        return out

    for key in data:
        if key not in (THRESHOLD, "defaults", "fluents", "actions"):
            problem(key, f"`{key}` is not a section of a calibration",
                    help="the sections are commit_threshold, defaults, fluents and actions")
    defaults = {**DEFAULT.defaults, **numbers(data.get("defaults", {}), DEFAULT_KEYS, "defaults")}
    threshold = data.get(THRESHOLD, DEFAULT.commit_threshold)
    if isinstance(threshold, bool) or not isinstance(threshold, (int, float)) or not 0.5 < threshold <= 1:
        problem(THRESHOLD, f"`{THRESHOLD}` must be above 0.5 and at most 1, not {threshold!r}",
                help="at 0.5 or below a literal and its negation could both be committed",
                name="probability-out-of-range")
        threshold = DEFAULT.commit_threshold
    basic = sorted(p.name for p in sig.fluents() if p.kind == BASIC)
    fluents = named("fluents", basic, FLUENT_KEYS)
    actions = named("actions", sorted(p.name for p in sig.actions()), ACTION_KEYS)
    calibration = Calibration(defaults, float(threshold), fluents, actions)
    for name in [None] + basic:
        hit, false_alarm = ((defaults[P_TRUE], defaults[P_FALSE]) if name is None else
                            (calibration.fluent(name, P_TRUE), calibration.fluent(name, P_FALSE)))
        if hit <= false_alarm:
            problem(name or P_TRUE, f"p(observed | true) = {hit} is not above p(observed | false) = "
                    f"{false_alarm}{f' for `{name}`' if name else ''}: observing a literal would not "
                    "raise the belief in it", name="probability-out-of-range")
            break
    return calibration


def _locate(path: str, text: str, key: str) -> ast.Span:
    """Where a key first appears in the file (quoted in JSON, bare in TOML)."""
    for needle in (f'"{key}"', key):
        index = text.find(needle)
        if index >= 0:
            return ast.span_at(path, text, index, len(needle))
    return ast.Span(path, 1, 1, 1, 2)


# --- uniqueness and the schemas ----------------------------------------------------

@dataclass(frozen=True, slots=True)
class Uniqueness:
    """A state constraint making ``fluent`` functional in its last argument, for
    keys of the sorts ``key`` and values of the sort ``values``."""

    fluent: str
    key: tuple[str, ...]
    values: str
    span: ast.Span


def uniqueness(model: Model) -> list[Uniqueness]:
    """The uniqueness state constraints of the domain, in source order."""
    found = []
    for checked in model.constraints:
        node = checked.node
        head = node.head
        args = head.atom.args
        if not head.negated or not args or not all(isinstance(a, ast.Variable) for a in args):
            continue
        *keys, y2 = [a.name for a in args]
        if len(set(keys)) != len(keys) or y2 in keys:
            continue
        same = [c for c in node.body if isinstance(c, ast.Literal) and c.atom.name == head.atom.name]
        if len(same) != 1 or same[0].negated:
            continue
        other = [a.name if isinstance(a, ast.Variable) else None for a in same[0].atom.args]
        y1 = other[-1]
        if other[:-1] != keys or y1 is None or y1 == y2:
            continue
        rest = [c for c in node.body if c is not same[0]]
        differ = [c for c in rest if isinstance(c, ast.Comparison)]
        narrowing = [c for c in rest if isinstance(c, ast.Literal)]
        if len(differ) != 1 or differ[0].op != "!=" or \
                {_name(differ[0].left), _name(differ[0].right)} != {y1, y2}:
            continue
        if not all(c.atom.name in model.signature.sorts and not c.negated for c in narrowing):
            continue
        sorts = dict(checked.sorts)
        value_sorts = sorts.get(y2, ())
        key_sorts = [sorts.get(k, ()) for k in keys]
        if len(value_sorts) != 1 or sorts.get(y1) != value_sorts or any(len(s) != 1 for s in key_sorts):
            continue
        found.append(Uniqueness(head.atom.name, tuple(s[0] for s in key_sorts), value_sorts[0], node.span))
    return found


def _name(term) -> str | None:
    return term.name if isinstance(term, ast.Variable) else None


def belief_schemas(model: Model, calibration: Calibration = DEFAULT) -> dict[str, dict]:
    """The JSON belief schema of every action, by action name."""
    sig = model.signature
    groups: dict[str, list[Uniqueness]] = {}
    for unique in uniqueness(model):
        groups.setdefault(unique.fluent, []).append(unique)
    for fluent, found in groups.items():
        found.sort(key=lambda u: -len(sig.members(u.values)))
    effects: dict[str, list[dict]] = {}
    for checked in model.causal_laws:
        effects.setdefault(checked.node.action.name, []).append(_effect(checked.node))
    schemas = {}
    for name, relevance in lifted_relevance(model).items():
        action = sig.predicates[name]
        variables, derived = [], []
        for fluent_name in relevance.fluents:
            fluent = sig.predicates[fluent_name]
            if fluent.kind != BASIC:
                derived.append({"fluent": fluent.name, "args": list(fluent.args)})
                continue
            variables.extend(_families(fluent, groups.get(fluent.name, []), model, calibration))
        schemas[name] = {
            "action": {"name": name, "kind": action.kind, "args": list(action.args)},
            "relevant": {"changed": list(relevance.changed), "conditions": list(relevance.conditions),
                         "fluents": list(relevance.fluents), "sorts": list(relevance.sorts)},
            "variables": variables,
            "derived": derived,
            "outcome": {P_SUCCESS: calibration.action(name, P_SUCCESS),
                        "effects": effects.get(name, [])},
        }
    return schemas


def _families(fluent, found: list[Uniqueness], model: Model, calibration: Calibration) -> list[dict]:
    sig = model.signature
    common = {"fluent": fluent.name, "args": list(fluent.args),
              "observation": {P_TRUE: calibration.fluent(fluent.name, P_TRUE),
                              P_FALSE: calibration.fluent(fluent.name, P_FALSE)},
              PRIOR: calibration.fluent(fluent.name, PRIOR)}
    families = [{**common, "kind": "categorical", "key": list(u.key),
                 "domain": {"type": "sort", "sort": u.values, "none": True},
                 "source": _where(u.span)} for u in found]
    # At compile time: do the families take in every ground atom of the fluent?
    whole_keys = [u for u in found if all(set(sig.members(declared)) <= set(sig.members(narrowed))
                                          for declared, narrowed in zip(fluent.args, u.key))]
    taken = set().union(*(sig.members(u.values) for u in whole_keys))
    if not whole_keys or not set(sig.members(fluent.args[-1])) <= taken:
        families.append({**common, "kind": "bernoulli", "domain": {"type": "boolean"},
                         "residual": bool(found)})
    return families


def _effect(node: ast.CausalLaw) -> dict:
    return {"action": term_text(node.action), "literal": term_text(node.head.atom),
            "negated": node.head.negated,
            "if": [_condition_text(c) for c in node.body], "source": _where(node.span)}


def _condition_text(condition) -> str:
    if isinstance(condition, ast.Comparison):
        return f"{term_text(condition.left)} {condition.op} {term_text(condition.right)}"
    if isinstance(condition, ast.Naf):
        return "not " + _condition_text(condition.literal)
    return ("-" if condition.negated else "") + term_text(condition.atom)


def _where(span: ast.Span) -> str:
    return f"{ast.file_name(span.path)}:{span.line}:{span.column}"


def manifest_fields(model: Model, calibration: Calibration | None) -> dict:
    """What the belief adds to the manifest: calibration, relevance names, schemas."""
    calibration = calibration or DEFAULT
    return {
        "calibration": calibration.to_json(),
        "relevance": {"part": PART, "changed": CHANGED, "object": RELEVANT_OBJECT,
                      "fluent": RELEVANT_FLUENT},
        "schemas": belief_schemas(model, calibration),
    }


def render_text(schemas: dict[str, dict], calibration: Calibration) -> str:
    """The schemas for a reader: one paragraph per action."""
    lines = [f"commit threshold {calibration.commit_threshold:g}"
             + (f" (calibration {calibration.path})" if calibration.path else " (default calibration)")]
    for name, schema in schemas.items():
        action = schema["action"]
        outcome = schema["outcome"]
        lines += ["", f"{action['kind']} action {name}({', '.join(action['args'])}): "
                      f"p(success) {outcome[P_SUCCESS]:g}"]
        for effect in outcome["effects"]:
            condition = f" if {', '.join(effect['if'])}" if effect["if"] else ""
            lines.append(f"  causes {'-' if effect['negated'] else ''}{effect['literal']}{condition}"
                         f"   ({effect['source']})")
        for variable in schema["variables"]:
            obs = variable["observation"]
            model_text = (f"p(obs|true) {obs[P_TRUE]:g}, p(obs|false) {obs[P_FALSE]:g}, "
                          f"prior {variable[PRIOR]:g}")
            if variable["kind"] == "categorical":
                key = ", ".join(variable["key"])
                lines.append(f"  categorical {variable['fluent']}({key}, _) over "
                             f"{variable['domain']['sort']} + none: {model_text}")
            else:
                args = ", ".join(variable["args"])
                extra = " (atoms no categorical family covers)" if variable.get("residual") else ""
                lines.append(f"  bernoulli   {variable['fluent']}({args}){extra}: {model_text}")
        for derived in schema["derived"]:
            lines.append(f"  derived     {derived['fluent']}({', '.join(derived['args'])})")
    return "\n".join(lines) + "\n"
