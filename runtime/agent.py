"""The agent of the mixed architecture: ASP plans and explains, each action runs
with a belief over its relevant part (Colaco and Sridharan, Sec. 3).

For the next action of its plan the agent takes the action's relevant part of
the transition from its history (``HistorySession``: one a run, grown a step an
action), sets the prior from what the history says, predicts the outcome, asks the world to execute the action and to
look for the belief's literals, and updates the belief by Bayes' rule after each
look, until every literal the action is expected to change is decided (its
belief, or its complement's, at the commit threshold) or the look limit is
reached. An attempt whose outcome the looks deny is tried again, up to a limit:
the probabilistic level absorbs motion errors. What crossed the threshold is
committed to the history as ``obs`` facts, with the action as ``hpd``.

Before each action the agent checks that the rest of its plan still reaches the
goal from what it now believes (``alc.history.follows``); if not, it plans again
(``alc.history.plan_problem``, the planner of ``alc plan``), which explains an
inconsistent history by a minimal set of exogenous actions first, as ``alc
explain`` does (``alc.history.diagnose``). The explanation's exogenous actions are
kept as assumed; when a later observation contradicts them, the recorded history
is explained anew.

Two policies share the loop: ``mixed`` (the above) and ``asp`` (ASP-only: each
action executed once, one look for the literals it is expected to change, and
each reading taken as true and committed at once).
"""

from __future__ import annotations

import re
import time
from dataclasses import dataclass, field, replace
from typing import Callable

import clingo

from alc.errors import AlcError, NoAnswerSet, SolveError
from alc.history import DOUBT, Diagnosis, Problem, certain, diagnose, follows, plan_problem
from alc.runtime.belief import Belief, bayes, instantiate
from alc.runtime.commit import commit
from alc.runtime.history import History, Record
from alc.runtime.interface import Looked, World
from alc.runtime.manifest import Manifest, ManifestError
from alc.runtime.transition import HistorySession
from alc.solve import TimeLimit

MIXED, ASP, GREEDY = "mixed", "asp", "prob"
POLICIES = (MIXED, ASP, GREEDY)
# Outcomes of a run (Trace.outcome).
REACHED, NO_PLAN, STEP_LIMIT, UNEXPLAINED, TIME_LIMIT = \
    "reached", "no-plan", "step-limit", "unexplained", "time-limit"

Emit = Callable[[str, dict], None]


@dataclass
class Metrics:
    """What a run counts and how long its parts took (wall seconds)."""

    actions: int = 0
    attempts: int = 0
    looks: int = 0
    commits: int = 0
    wrong_commits: int = 0
    diagnoses: int = 0
    plans: int = 0
    replans: int = 0
    failures: int = 0                # actions taken back as failed without effect
    checks_skipped: int = 0          # plans kept without a check: the commits were as expected
    largest_belief: int = 0          # the most probabilities one action's belief kept
    world_seconds: float = 0.0
    planning_seconds: float = 0.0
    diagnosis_seconds: float = 0.0
    belief_seconds: float = 0.0
    check_seconds: float = 0.0

    def to_json(self) -> dict:
        return {name: round(value, 6) if isinstance(value, float) else value
                for name, value in self.__dict__.items()}

    @staticmethod
    def from_json(data: dict) -> Metrics:
        metrics = Metrics()
        for name, value in data.items():
            if hasattr(metrics, name):
                setattr(metrics, name, type(getattr(metrics, name))(value))
        return metrics


@dataclass
class Decision:
    """What the agent does next: an action, or the run's outcome."""

    action: str | None = None
    outcome: str | None = None
    message: str = ""


class TimeLimitReached(AlcError):
    """A solver call reached its time limit."""


@dataclass
class Agent:
    """Decides and believes; knows the world only through ``World``.

    threshold: the commit threshold (the manifest's by default, 0.85)
    looks:     looks per attempt of an action at most (the paper's "time limit")
    min_looks: looks per attempt at least: one look after a confident prediction
               can cross the threshold alone
    confidence: the belief (in a literal or its complement) at which the agent
               stops looking; what crossed ``threshold`` by then is committed. Above
               the threshold, so that a commit rests on more than the first look
               that crossed it (at 0.85 a single look after a confident prediction
               does, and is wrong about one time in ten when the action failed)
    attempts:  executions of one action before what was seen is committed
    horizon:   the longest plan searched for
    time_limit: seconds for each solver call (None: unbounded)
    """

    artifact: Manifest
    policy: str = MIXED
    threshold: float | None = None
    looks: int = 8
    min_looks: int = 2
    confidence: float = 0.97
    attempts: int = 5
    horizon: int = 40
    time_limit: float | None = None
    history: History = field(init=False)
    plan: list[str] | None = field(init=False, default=None)
    metrics: Metrics = field(init=False, default_factory=Metrics)
    explanation: list[str] | None = field(init=False, default=None)
    scene: dict[str, float] = field(init=False, default_factory=dict)
    committed_scene: dict[str, bool] = field(init=False, default_factory=dict)
    readings: dict[str, int] = field(init=False, default_factory=dict)
    _undone: dict[int, int] = field(init=False, default_factory=dict)
    # Whether what the last action committed is what every preferred answer set of
    # the history said it would be (``act``): then the plan still reaches the goal.
    _confirmed: bool = field(init=False, default=False)
    _session: HistorySession | None = field(init=False, default=None, repr=False)

    def __post_init__(self):
        if self.policy not in POLICIES:
            raise ValueError(f"unknown policy {self.policy!r}: one of {', '.join(POLICIES)}")
        if self.artifact.restoring is None and self.policy != GREEDY:
            raise ManifestError(f"{self.artifact.path.name} (format {self.artifact.version}) does not say how its "
                                "history is reasoned with (manifest 1.4 on): compile the domain again")
        if self.threshold is None:
            self.threshold = self.artifact.commit_threshold
        self.history = History(self.artifact)

    # --- the state a journal's checkpoint keeps ---------------------------------------

    def to_json(self) -> dict:
        history = self.history
        return {"now": history.now, "records": [r.to_json() for r in history.records],
                "assumed": [r.to_json() for r in history.assumed], "plan": self.plan,
                "scene": self.scene, "committed_scene": self.committed_scene, "readings": self.readings,
                "explanation": self.explanation, "undone": {str(k): v for k, v in self._undone.items()},
                "metrics": self.metrics.to_json()}

    def from_json(self, state: dict) -> None:
        """Take up the state ``to_json`` gave (KeyError, TypeError, ValueError if
        it is not one)."""
        history = self.history
        now, plan = state["now"], state["plan"]
        if isinstance(now, bool) or not isinstance(now, int) or not history.start <= now <= history.start + 100_000:
            raise ValueError(f"not a step of this run: {now!r}")
        if plan is not None and (not isinstance(plan, list) or not all(isinstance(a, str) for a in plan)):
            raise ValueError(f"not a plan: {plan!r}")
        history.records = [Record.from_json(r) for r in state["records"]]
        history.assumed = [Record.from_json(r) for r in state["assumed"]]
        if sum(1 for r in history.records if r.value is None) != now - history.start:
            raise ValueError(f"step {now} is not where the records' {len(history.records)} entries end")
        history.now = now
        self.plan = [Record.from_json([a, 0]).atom for a in plan] if plan is not None else None
        if state["explanation"] is not None and not isinstance(state["explanation"], list):
            raise ValueError(f"not a list of explanations: {state['explanation']!r}")
        self.scene = {str(k): float(v) for k, v in state["scene"].items()}
        self.committed_scene = {str(k): bool(v) for k, v in state["committed_scene"].items()}
        self.readings = {str(k): int(v) for k, v in state["readings"].items()}
        self.explanation = state["explanation"]
        self._undone = {int(k): int(v) for k, v in state["undone"].items()}
        self.metrics = Metrics.from_json(state["metrics"])

    # --- reasoning ------------------------------------------------------------------

    def problem(self, assumed: bool = True) -> Problem:
        return Problem(tuple(self.history.programs(assumed)), self.history.now, self.artifact.agent_actions(),
                       self.artifact.has_exogenous, bool(self.artifact.restoring))

    def _deadline(self) -> dict:
        return {"deadline": None if self.time_limit is None else time.monotonic() + self.time_limit}

    def _timed(self, bucket: str, call):
        started = time.perf_counter()
        try:
            return call()
        except TimeLimit as error:
            raise TimeLimitReached(str(error)) from None
        finally:
            setattr(self.metrics, bucket, getattr(self.metrics, bucket) + time.perf_counter() - started)

    def decide(self, emit: Emit, undo: bool = True) -> Decision:
        """The next action: the plan's next one if the rest of the plan still
        reaches the goal, else the first of a new plan; or the run's outcome.
        When not even exogenous actions explain what was committed after the last
        action (``undo``), the action is taken to have failed without effect (the
        domain has no way to say so: a move that fell short after every attempt):
        it and its commits are taken back and the plan goes on from before it."""
        reason = "no plan yet"
        confirmed, self._confirmed = self._confirmed, False
        if self.plan and confirmed:
            # The plan was found in a preferred answer set of the history, in which
            # the action it had next happened; every preferred one agreed on what
            # was then committed, so that answer set is still one of the history's,
            # and the rest of the plan still reaches the goal in it: no solver call.
            self.metrics.checks_skipped += 1
            return Decision(self.plan[0])
        if self.plan:
            remaining = list(self.plan)
            if self._timed("check_seconds", lambda: follows(self.problem(), remaining, **self._deadline())):
                return Decision(self.plan[0])
            reason = "the rest of the plan no longer reaches the goal from what is believed"
        elif self.plan is not None:
            reason = "the plan is done"
        result = self._timed("planning_seconds", lambda: plan_problem(self.problem(), self.horizon,
                                                                      **self._deadline()))
        if result.status == "inconsistent" and self.history.assumed:
            # The explanation held so far no longer fits what was seen since.
            self.history.assume([])
            result = self._timed("planning_seconds", lambda: plan_problem(self.problem(), self.horizon,
                                                                          **self._deadline()))
        if result.status == "inconsistent":
            emit("inconsistent", {"message": "no explanation restores the history's consistency"})
            if undo and self._undo(emit):
                return self.decide(emit, undo=False)
            return Decision(outcome=UNEXPLAINED, message="no explanation restores the history's consistency")
        if result.assumed:
            emit("inconsistent", {"message": "what was observed contradicts what the history says"})
            result = self._explain(emit, result)
        if result.status != "found":
            return Decision(outcome=NO_PLAN, message=f"no plan of at most {self.horizon} steps reaches the goal")
        self.metrics.plans += 1
        actions = [a for step in result.plans[0] for a in step.actions]
        if not actions:
            if self._timed("check_seconds", lambda: certain(self.problem(), **self._deadline())):
                self.plan = []
                return Decision(outcome=REACHED, message="the goal is believed to hold")
            # The goal may hold, but the history does not say it does: plan from
            # the answer sets in which it does not hold yet, and find out.
            doubt = replace(self.problem(), programs=self.problem().programs + (DOUBT,))
            result = self._timed("planning_seconds", lambda: plan_problem(doubt, self.horizon,
                                                                          **self._deadline()))
            actions = [a for step in result.plans[0] for a in step.actions] \
                if result.status == "found" and not result.assumed else []
            if not actions:
                return Decision(outcome=NO_PLAN, message="the goal may hold, but the history does not say so, "
                                                         "and no plan makes it sure")
            reason = "the goal may hold, but the history does not say so"
        replanned = self.plan is not None
        self.metrics.replans += replanned
        self.plan = actions
        emit("plan", {"actions": actions, "length": len(actions), "replan": replanned, "reason": reason})
        return Decision(actions[0])

    def _undo(self, emit: Emit) -> bool:
        step = self.history.now - 1
        if self._undone.get(step, 0) >= 2:   # the same step failed so twice: not a fluke
            return False
        undone = self.history.undo()
        if undone is None:
            return False
        self._undone[step] = self._undone.get(step, 0) + 1
        action, dropped = undone
        for record in dropped:
            self.committed_scene.pop(record.atom, None)
        self.metrics.failures += 1
        self.plan = [action] + list(self.plan or [])
        emit("failed", {"action": action, "dropped": [r.fact() for r in dropped],
                        "message": "no explanation fits what was seen after it: taken to have had no effect"})
        return True

    def _explain(self, emit: Emit, planned) -> object:
        """Take up an explanation of the history and plan with it: every minimal
        explanation is listed, and the agent keeps the first under which the goal
        does not hold yet, so that it acts to find out rather than conclude that
        the task is done on the strength of an assumption (a guest not found where
        expected may have walked to the table's own place: one explanation of three
        would end the run). The planner's own choice, ``planned``, where none differs
        (its explanation is then of the recorded history and what was assumed)."""
        self.metrics.diagnoses += 1
        # The recorded history is explained anew: an explanation taken up before
        # that what was seen since contradicts is dropped, not added to.
        held: list[tuple[str, int]] = []
        self.history.assume([])
        found = self._timed("diagnosis_seconds", lambda: diagnose(self.problem(), **self._deadline()))
        candidates = [list(exogenous) for exogenous, _ in found.models] if found is not None else []
        chosen, result = [_exogenous(atom) for atom in planned.assumed], planned
        first = None
        for exogenous in candidates:
            self.history.assume(held + exogenous)
            trial = self._timed("planning_seconds", lambda: plan_problem(self.problem(), self.horizon,
                                                                         **self._deadline()))
            if trial.status == "found" and not trial.assumed:
                first = first or (exogenous, trial)
                if trial.length:
                    chosen, result = exogenous, trial
                    break
        else:
            # Under every explanation the goal holds already (or none plans): the
            # first one, of the recorded history as a whole, not the planner's,
            # which explained only what the explanation held before did not.
            if first is not None:
                chosen, result = first
        self.history.assume(held + chosen)
        alternatives = self.explanations(found) if found is not None else []
        self.explanation = alternatives
        emit("explanation", {"chosen": [f"{a} at step {i}" for a, i in chosen], "alternatives": alternatives})
        return result

    def explanations(self, diagnosis: Diagnosis) -> list[list[str]]:
        """Each minimal explanation as text: exogenous actions and the literals
        that CR rules conclude (defaults that do not hold are left out)."""
        rules = {rule.name: rule for rule in self.artifact.rules}
        shown = []
        for exogenous, applied in diagnosis.models:
            items = [f"{action} at step {step}" for action, step in exogenous]
            for instance in applied:
                rule = rules.get(instance.name)
                if rule is not None and rule.kind == "cr_rule":
                    items.append(f"{_instantiate(rule, instance)} (by {rule.name})")
            if items not in shown:
                shown.append(items)
        return shown

    # --- acting -------------------------------------------------------------------------

    def act(self, action: str, world: World, emit: Emit, truth=None) -> None:
        """Execute ``action`` at the current step, probabilistically (``mixed``) or
        once (``asp``), and commit what was believed to the history."""
        step = self.history.now
        try:
            transition = self._timed("belief_seconds", lambda: self._transition(action, step))
        except (NoAnswerSet, SolveError) as error:
            # decide() found the plan executable: the runtime's reading of the
            # history and the planner's disagree, which is a bug, not bad input.
            raise RuntimeError(f"the history does not execute {action}, which the plan has next: {error}") \
                from None
        started = time.perf_counter()
        prior = instantiate(self.artifact.schema(action), transition, action)
        self.metrics.largest_belief = max(self.metrics.largest_belief, prior.size)
        belief = prior.predict()
        # What the action is expected to change, among the belief's variables
        # (defined fluents are derived, not believed).
        expected = {atom: value for atom, value in transition.expected().items() if atom in belief.index}
        self.metrics.belief_seconds += time.perf_counter() - started
        self.metrics.actions += 1
        if self.policy == ASP:
            facts = self._act_once(action, world, emit, belief, expected, step)
        else:
            facts = self._act_probabilistically(action, world, emit, belief, expected)
        self._commit(emit, facts, truth)
        self.history.act(action, facts)
        self._confirmed = bool(self.plan) and self.plan[0] == action and all(
            transition.after.get(atom) is value for atom, value in map(_fact_atom, facts))
        self.plan = self.plan[1:] if self.plan else self.plan

    def _transition(self, action: str, step: int):
        """The relevant part of the next transition, from the run's one session over
        the history (``HistorySession``), made anew when the history changed
        otherwise than by the agent's own actions and commits."""
        history, deadline = self.history, self._deadline()["deadline"]
        session, self._session = self._session, None   # none while it may be half grown
        if session is None or not session.follows(history.records, history.assumed, step):
            session = HistorySession(self.artifact, history.programs(), step, history.records, history.assumed,
                                     deadline)
        transition = session.transition(action, deadline)
        self._session = session
        return transition

    def _act_probabilistically(self, action, world, emit, belief: Belief, expected: dict) -> tuple[str, ...]:
        atoms = belief_atoms(belief)
        for attempt in range(1, self.attempts + 1):
            self._execute(action, world, emit, attempt)
            for look in range(1, self.looks + 1):
                looked = self._look(world, atoms)
                started = time.perf_counter()
                belief = belief.update(belief.resolve(looked.seen.items()))
                self.metrics.belief_seconds += time.perf_counter() - started
                if look >= self.min_looks and all(_decided(belief, atom, self.confidence) for atom in expected):
                    break
            emit("belief", {"action": action, "attempt": attempt, "looks": look,
                            "expected": {atom: round(_p(belief, atom, value), 4)
                                         for atom, value in sorted(expected.items())}})
            if all(_p(belief, atom, value) >= self.threshold for atom, value in expected.items()):
                break
            if attempt < self.attempts:
                belief = belief.predict(rebase=False)
        return commit(belief, self.threshold)

    def _act_once(self, action, world, emit, belief: Belief, expected: dict, step: int) -> tuple[str, ...]:
        self._execute(action, world, emit, 1)
        looked = self._look(world, sorted(expected))
        emit("belief", {"action": action, "attempt": 1, "looks": 1,
                        "expected": {atom: 1.0 if looked.seen.get(atom) == value else 0.0
                                     for atom, value in sorted(expected.items())}})
        return tuple(sorted(f"obs({atom},{'true' if seen else 'false'},{step + 1})."
                            for atom, seen in looked.seen.items()))

    def _execute(self, action: str, world: World, emit: Emit, attempt: int) -> None:
        executed = world.execute(action)
        self.metrics.attempts += 1
        self.metrics.world_seconds += executed.seconds

    def _look(self, world: World, atoms: list[str]) -> Looked:
        looked = world.look(atoms)
        self.metrics.looks += 1
        self.metrics.world_seconds += looked.seconds
        return looked

    def perceive(self, world: World, emit: Emit, truth=None) -> None:
        """Read what the world shows unasked (a partial scene description) until
        every atom in view is decided (after ``min_looks`` readings, at the
        ``confidence``) or ``looks`` readings were made (one, for ``asp``), and
        commit what is believed, about the current state."""
        sure = max(self.threshold, self.confidence)
        looked = Looked()
        for reading in range(1, (1 if self.policy == ASP else self.looks) + 1):
            looked = world.scene()
            if not looked.seen:
                break
            self.metrics.world_seconds += looked.seconds
            for atom, seen in sorted(looked.seen.items()):
                self.scene[atom] = bayes(self.scene.get(atom, 0.5), seen, *self.artifact.observation(
                    atom.split("(", 1)[0]))
                self.readings[atom] = self.readings.get(atom, 0) + 1
            if reading >= self.min_looks and all(max(self.scene[a], 1 - self.scene[a]) >= sure
                                                 for a in looked.seen):
                break
        if not self.scene:
            return
        facts = []
        for atom, p in sorted(self.scene.items()):
            # As for looks: at least min_looks readings, and the confidence, before
            # the threshold commits (from a prior of 0.5 one sighting gives 0.9).
            value = None if self.readings.get(atom, 0) < self.min_looks else \
                True if p >= sure else False if 1 - p >= sure else None
            if self.policy == ASP:   # each reading taken as true at once
                value = looked.seen.get(atom, self.committed_scene.get(atom))
            if value is not None and self.committed_scene.get(atom) != value:
                self.committed_scene[atom] = value
                facts.append(f"obs({atom},{'true' if value else 'false'},{self.history.now}).")
        if facts:
            self._commit(emit, tuple(facts), truth)
            self.history.observe(facts)
            self._confirmed = False   # what was seen may not be what the plan's answer set says
            if self.artifact.restoring:
                found = self._timed("diagnosis_seconds", lambda: diagnose(self.problem(), **self._deadline()))
                alternatives = self.explanations(found) if found is not None else []
                if alternatives != self.explanation:
                    self.explanation = alternatives
                    emit("explanation", {"chosen": [], "alternatives": alternatives})

    def _commit(self, emit: Emit, facts: tuple[str, ...], truth) -> None:
        if not facts:
            return
        self.metrics.commits += len(facts)
        wrong = []
        if truth is not None:
            for fact in facts:
                atom, value = _fact_atom(fact)
                if truth(atom) != value:
                    wrong.append(fact)
            self.metrics.wrong_commits += len(wrong)
        emit("commit", {"facts": list(facts), **({"wrong": wrong} if truth is not None else {})})


def make_agent(artifact: Manifest, policy: str = MIXED, **settings) -> Agent:
    """The agent of a policy: ``mixed`` and ``asp`` (Agent), ``prob``
    (alc.runtime.greedy.GreedyAgent); ``settings`` as Agent takes them."""
    if policy == GREEDY:
        from alc.runtime.greedy import GreedyAgent

        return GreedyAgent(artifact, **settings)
    return Agent(artifact, policy, **settings)


def belief_atoms(belief: Belief) -> list[str]:
    """The atoms a belief can be updated on: its Bernoulli atoms and the named
    categories of its categorical variables."""
    return list(belief.atoms) + [c for c in belief.categories if c is not None]


def _p(belief: Belief, atom: str, value: bool) -> float:
    p = belief.probability(atom)
    return p if value else 1 - p


def _decided(belief: Belief, atom: str, threshold: float) -> bool:
    p = belief.probability(atom)
    return p >= threshold or 1 - p >= threshold


def _exogenous(atom: str) -> tuple[str, int]:
    """("lock(d2)", 0) from the planner's `expl(lock(d2),0)`."""
    symbol = clingo.parse_term(atom)
    action, step = symbol.arguments
    return str(action), step.number


def _fact_atom(fact: str) -> tuple[str, bool]:
    symbol = clingo.parse_term(fact.rstrip("."))
    return str(symbol.arguments[0]), symbol.arguments[1].name == "true"


_VARIABLE = re.compile(r"(?<![A-Za-z0-9_'])[A-Z_][A-Za-z0-9_']*")


def _instantiate(rule, instance: clingo.Symbol) -> str:
    """The literal a rule's instance explains, its variables replaced by the
    instance's arguments."""
    binding = dict(zip(rule.variables, (str(a) for a in instance.arguments)))
    return _VARIABLE.sub(lambda m: binding.get(m.group(0), m.group(0)), rule.explains)
