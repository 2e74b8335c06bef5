"""The belief over one action's relevant fluents, as numpy arrays, and its updates.

``instantiate`` turns an action's schema and a ``Transition`` into a ``Belief``:

- a Bernoulli variable per relevant basic atom that no categorical family takes,
  ``p[i] = P(atom holds)``;
- a categorical variable per relevant key of a functional fluent (e.g. the place
  of rob1), over the key's relevant values plus ``none``; all categories lie in
  one flat array ``q``, variable ``j`` owning ``q[starts[j]:starts[j+1]]`` with
  ``none`` last.

The prior comes from s1: a literal known to hold gets ``prior_confidence``, one
known not to hold gets the complement, an unknown one is uniform. ``predict``
applies the action's outcome model to the variables the action is expected to
change: with probability ``p_success`` the expected value, otherwise the prior
(the action failed). ``update`` applies a batch of observations by Bayes' rule,
Eq. 9 of the paper for a Bernoulli variable,

    p(E | O) = p(O | E) p(E) / (p(O | E) p(E) + p(O | -E) p(-E)),

and its categorical analogue, p(v | O_u) proportional to p(v) p(O_u | v), with
p(O_u | v) = p(O | E) when v = u and p(O | -E) otherwise (and the complements for
an observation that u is *not* seen). Several observations in one batch multiply
their likelihoods; the arithmetic is in logarithms, summed with ``np.bincount``.
A ``Belief`` is never changed in place: every step returns a new one.
"""

from __future__ import annotations

from dataclasses import dataclass, fields
from types import MappingProxyType
from typing import Iterable, Mapping

import clingo
import numpy as np

from alc.runtime.manifest import CATEGORICAL, Family, Schema
from alc.runtime.transition import Transition

BERN, CAT = "bernoulli", "categorical"


@dataclass(frozen=True, slots=True)
class Observations:
    """A batch of observations resolved against one belief's observation model
    (``Belief.batch``, ``Belief.resolve``): array positions, and each observation's log
    likelihood ratio, log p(O | -E) - log p(O | E) for a Bernoulli variable and
    log p(O | v) - log p(O | other) at the observed category for a categorical one."""

    bernoulli: np.ndarray
    bernoulli_log: np.ndarray
    categorical: np.ndarray
    categorical_log: np.ndarray


@dataclass(frozen=True, slots=True)
class Belief:
    """The belief of one ground action in one transition (see the module docstring)."""

    action: str
    step: int
    p_success: float
    atoms: tuple[str, ...]
    p: np.ndarray
    hit: np.ndarray
    false_alarm: np.ndarray
    expected_p: np.ndarray        # expected value after the action, NaN if unchanged
    keys: tuple[str, ...]
    categories: tuple[str | None, ...]
    q: np.ndarray
    starts: np.ndarray
    segment: np.ndarray
    segment_hit: np.ndarray
    segment_false_alarm: np.ndarray
    expected_q: np.ndarray        # per variable: index into q of the expected value, -1 if unchanged
    baseline_p: np.ndarray        # the belief the commit threshold is crossed from
    baseline_q: np.ndarray
    index: Mapping[str, tuple[str, int]]

    @property
    def size(self) -> int:
        """The number of probabilities the belief keeps."""
        return int(self.p.size + self.q.size)

    def probability(self, atom: str) -> float:
        """The belief that a relevant atom holds."""
        kind, position = self.position(atom)
        return float(self.p[position] if kind == BERN else self.q[position])

    def distribution(self, key: str) -> dict[str | None, float]:
        """A categorical variable's distribution, e.g. ``distribution("has_location(rob1)@place")``."""
        j = self.keys.index(key)
        end = self.starts[j + 1] if j + 1 < len(self.starts) else self.q.size
        return {self.categories[i]: float(self.q[i]) for i in range(self.starts[j], end)}

    def position(self, atom: str) -> tuple[str, int]:
        """Where an atom's probability is: ("bernoulli", index into p) or
        ("categorical", index into q). KeyError if it is not relevant."""
        found = self.index.get(atom)
        if found is None:
            found = self.index.get(str(clingo.parse_term(atom)))
        if found is None:
            raise KeyError(f"{atom} is not a variable of the belief of {self.action}: "
                           "it is not relevant to this transition")
        return found

    def batch(self, bernoulli: np.ndarray, bernoulli_seen: np.ndarray, categorical: np.ndarray,
              categorical_seen: np.ndarray) -> Observations:
        """Observations at known positions (``position``), with whether each was seen:
        the likelihood arithmetic, vectorised."""
        bernoulli, categorical = np.asarray(bernoulli, dtype=np.intp), np.asarray(categorical, dtype=np.intp)
        hit, false_alarm = self.hit[bernoulli], self.false_alarm[bernoulli]
        bernoulli_log = np.log(np.where(bernoulli_seen, false_alarm, 1 - false_alarm)
                               / np.where(bernoulli_seen, hit, 1 - hit))
        j = self.segment[categorical]
        hit, false_alarm = self.segment_hit[j], self.segment_false_alarm[j]
        categorical_log = np.log(np.where(categorical_seen, hit / false_alarm, (1 - hit) / (1 - false_alarm)))
        return Observations(bernoulli, bernoulli_log, categorical, categorical_log)

    def resolve(self, observations: Iterable[tuple[str, bool]]) -> Observations:
        """A batch from (atom, seen) pairs; ``seen`` False: looked for and not seen."""
        b, bs, c, cs = [], [], [], []
        for atom, seen in observations:
            kind, position = self.position(atom)
            (b if kind == BERN else c).append(position)
            (bs if kind == BERN else cs).append(bool(seen))
        return self.batch(np.array(b, dtype=np.intp), np.array(bs, dtype=bool),
                          np.array(c, dtype=np.intp), np.array(cs, dtype=bool))

    def observe(self, atom: str, seen: bool) -> Belief:
        """The belief after one observation: ``atom`` was seen, or looked for and
        not seen. The same arithmetic as ``update``, on scalars."""
        kind, i = self.position(atom)
        if kind == BERN:
            p = self.p.copy()
            p[i] = bayes(float(p[i]), seen, float(self.hit[i]), float(self.false_alarm[i]))
            return self._evolve(p=p)
        j = int(self.segment[i])
        hit, false_alarm = float(self.segment_hit[j]), float(self.segment_false_alarm[j])
        q = self.q.copy()
        start, end = int(self.starts[j]), self._end(j)
        q[i] *= hit / false_alarm if seen else (1 - hit) / (1 - false_alarm)
        q[start:end] /= q[start:end].sum()
        return self._evolve(q=q)

    def update(self, batch: Observations) -> Belief:
        """The belief after a batch of independent observations (Bayes' rule)."""
        p, q = self.p, self.q
        if batch.bernoulli.size:
            # Eq. 9 divided through by p(O | E) and by p(E), in the odds; a long
            # stream may overflow exp(...) to inf (p = 0), never give 0/0.
            with np.errstate(over="ignore"):
                p = p / (p + (1 - p) * np.exp(np.bincount(batch.bernoulli, batch.bernoulli_log, p.size)))
        if batch.categorical.size:
            # p(O_u | v) is the false-alarm rate for every v but u, so only u's
            # ratio to it matters; subtracting each variable's maximum keeps exp finite.
            with np.errstate(divide="ignore"):
                weight = np.log(q) + np.bincount(batch.categorical, batch.categorical_log, q.size)
            weight = np.exp(weight - np.maximum.reduceat(weight, self.starts)[self.segment])
            q = weight / np.add.reduceat(weight, self.starts)[self.segment]
        return self._evolve(p=p, q=q)

    def predict(self, rebase: bool = True) -> Belief:
        """The belief after the action, before any observation: the outcome model
        applied to the variables it is expected to change. The commit threshold is
        crossed from this belief; with ``rebase`` False (the action attempted again)
        from the one it was crossed from before."""
        s = self.p_success
        changed = ~np.isnan(self.expected_p)
        p = np.where(changed, s * np.nan_to_num(self.expected_p) + (1 - s) * self.p, self.p)
        q = self.q.copy()
        for j in np.flatnonzero(self.expected_q >= 0):
            start, end = self.starts[j], self._end(j)
            q[start:end] *= 1 - s
            q[self.expected_q[j]] += s
        if not rebase:
            return self._evolve(p=p, q=q)
        return self._evolve(p=p, q=q, baseline_p=p, baseline_q=q)

    def _evolve(self, **changes) -> Belief:
        # dataclasses.replace re-runs __init__ through fields(): 9 us for this class,
        # the cost of a whole update of a small belief.
        new = object.__new__(Belief)
        for name in _FIELDS:
            object.__setattr__(new, name, changes[name] if name in changes else getattr(self, name))
        return new

    def _end(self, j: int) -> int:
        return int(self.starts[j + 1]) if j + 1 < len(self.starts) else int(self.q.size)


_FIELDS = tuple(f.name for f in fields(Belief))


def bayes(prior: float, seen: bool, hit: float, false_alarm: float) -> float:
    """Eq. 9 for one Bernoulli atom: the belief after it was seen (or looked for and
    not seen) by a sensor with p(seen | true) ``hit`` and p(seen | false) ``false_alarm``."""
    lt, lf = (hit, false_alarm) if seen else (1 - hit, 1 - false_alarm)
    return lt * prior / (lt * prior + lf * (1 - prior))


def instantiate(schema: Schema, transition: Transition, action: str | None = None) -> Belief:
    """The prior belief of ``action`` (default: the transition's only action) over
    the relevant atoms of the transition, following the action's schema."""
    action = action or (transition.actions[0] if transition.actions else schema.action)
    by_fluent: dict[str, list[Family]] = {}
    for family in schema.families:
        by_fluent.setdefault(family.fluent, []).append(family)
    bernoulli: list[tuple[str, Family]] = []
    segments: dict[tuple[str, int], list[str]] = {}
    segment_family: dict[tuple[str, int], Family] = {}
    for atom in transition.fluents:
        symbol = clingo.parse_term(atom)
        families = by_fluent.get(symbol.name)
        if not families:
            continue
        args = [str(a) for a in symbol.arguments]
        chosen = next((n for n, f in enumerate(families) if f.kind == CATEGORICAL
                       and _fits(transition, f, args)), None)
        if chosen is None:
            bernoulli.append((atom, families[0]))
            continue
        key = (f"{symbol.name}({','.join(args[:-1])})@{families[chosen].values}", chosen)
        segments.setdefault(key, []).append(atom)
        segment_family[key] = families[chosen]
    return _build(schema, transition, action, bernoulli, segments, segment_family)


def _fits(transition: Transition, family: Family, args: list[str]) -> bool:
    members = transition.members
    return (len(args) == len(family.key) + 1
            and all(a in members.get(s, ()) for a, s in zip(args, family.key))
            and args[-1] in members.get(family.values, ()))


def _build(schema, transition, action, bernoulli, segments, segment_family) -> Belief:
    before, after = transition.before, transition.after
    index: dict[str, tuple[str, int]] = {}
    p, hit, false_alarm, expected_p = [], [], [], []
    for i, (atom, family) in enumerate(bernoulli):
        c = family.prior_confidence
        p.append({True: c, False: 1 - c}.get(before.get(atom), 0.5))
        hit.append(family.p_observed_if_true)
        false_alarm.append(family.p_observed_if_false)
        new = after.get(atom)
        expected_p.append(float(new) if new is not None and new != before.get(atom) else np.nan)
        index[atom] = (BERN, i)
    keys, categories, q, starts, segment, s_hit, s_false, expected_q = [], [], [], [], [], [], [], []
    for j, (key, atoms) in enumerate(sorted(segments.items())):
        family = segment_family[key]
        atoms = sorted(atoms)
        starts.append(len(q))
        keys.append(key[0])
        q.extend(_categorical_prior([before.get(a) for a in atoms], family.prior_confidence))
        for atom in atoms:
            index[atom] = (CAT, len(categories))
            categories.append(atom)
        categories.append(None)
        segment.extend([j] * (len(atoms) + 1))
        s_hit.append(family.p_observed_if_true)
        s_false.append(family.p_observed_if_false)
        old, new = _category([before.get(a) for a in atoms]), _category([after.get(a) for a in atoms])
        expected_q.append(starts[-1] + new if new is not None and new != old else -1)
    p_array, q_array = np.array(p, dtype=float), np.array(q, dtype=float)
    return Belief(action, transition.step, schema.p_success, tuple(a for a, _ in bernoulli),
                  p_array, np.array(hit), np.array(false_alarm), np.array(expected_p, dtype=float),
                  tuple(keys), tuple(categories), q_array, np.array(starts, dtype=np.intp),
                  np.array(segment, dtype=np.intp), np.array(s_hit), np.array(s_false),
                  np.array(expected_q, dtype=np.intp), p_array, q_array, MappingProxyType(index))


def _category(values: list[bool | None]) -> int | None:
    """Which category is known to hold (the last, none, if every value is false)."""
    if True in values:
        return values.index(True)
    if values and all(v is False for v in values):
        return len(values)
    return None


def _categorical_prior(values: list[bool | None], confidence: float) -> list[float]:
    """The known category gets ``confidence`` and the rest share what is left; with
    no known category, the possible ones share ``confidence`` and the known-false
    ones the rest (all uniform when nothing is known false)."""
    n = len(values) + 1
    known = _category(values)
    if known is not None:
        return [confidence if i == known else (1 - confidence) / (n - 1) for i in range(n)]
    possible = [v is None for v in values] + [True]
    ruled_out = n - sum(possible)
    if not ruled_out:
        return [1 / n] * n
    return [confidence / sum(possible) if ok else (1 - confidence) / ruled_out for ok in possible]
