"""Committing beliefs to the ASP history, and checking what was committed.

``commit`` reports the relevant literals whose belief crossed the commit threshold
(the manifest's, 0.85 by default) since the action started, i.e. since
``Belief.predict``, as ``obs(f, true|false, step)`` facts about the state after
the action. A literal already believed above the threshold before any
observation (an unchanged fact the program already holds by inertia) is not
reported again. In a categorical variable, a committed value implies that the
other values are false, so their negations are not listed.

``accepts`` tells whether the compiled program, with its scenario, the actions
that were executed and the committed facts, still has an answer set: a commit
that contradicts the expected outcome makes it inconsistent, which is the signal
for diagnosis (``alc explain``).
"""

from __future__ import annotations

from typing import Iterable

import numpy as np

from alc.runtime.belief import Belief
from alc.runtime.manifest import Manifest
from alc.runtime.transition import answer_sets

DEFAULT_THRESHOLD = 0.85


def commit(belief: Belief, threshold: float = DEFAULT_THRESHOLD) -> tuple[str, ...]:
    """The ``obs`` facts of the literals that crossed ``threshold``, at the step after the action."""
    step = belief.step + 1
    facts = []
    for i, atom in enumerate(belief.atoms):
        if _crossed(belief.p[i], belief.baseline_p[i], threshold):
            facts.append(_obs(atom, True, step))
        elif _crossed(1 - belief.p[i], 1 - belief.baseline_p[i], threshold):
            facts.append(_obs(atom, False, step))
    ends = list(belief.starts[1:]) + [belief.q.size]
    for start, end in zip(belief.starts, ends):
        q, baseline = belief.q[start:end], belief.baseline_q[start:end]
        values = belief.categories[start:end - 1]
        decided = bool(np.any(q[:-1] >= threshold))
        for offset, atom in enumerate(values):
            if _crossed(q[offset], baseline[offset], threshold):
                facts.append(_obs(atom, True, step))
            elif not decided and _crossed(1 - q[offset], 1 - baseline[offset], threshold):
                facts.append(_obs(atom, False, step))
    return tuple(sorted(facts))


def _crossed(now: float, before: float, threshold: float) -> bool:
    return now >= threshold > before


def _obs(atom: str, value: bool, step: int) -> str:
    return f"obs({atom},{'true' if value else 'false'},{step})."


def accepts(manifest: Manifest, actions: Iterable[tuple[str, int]], facts: Iterable[str],
            programs: list[str] | None = None, deadline: float | None = None) -> bool:
    """Whether the artifact's programs (or ``programs``), with ``actions`` (ground
    action, step) happening and the committed ``facts``, have an answer set.
    alc.solve.TimeLimit if ``deadline`` (a ``time.monotonic()`` value) comes first."""
    committed = "#program base.\n" + "\n".join(facts) + "\n"
    _, models = answer_sets(manifest, actions, programs, extra=[committed], deadline=deadline)
    return bool(models)
