"""The greedy probabilistic agent, the paper's second baseline (policy ``prob``).

"A (greedy) probabilistic approach that maintains a probabilistic belief
distribution and heuristically selects actions (and makes decisions) based on
the most likely state" (Colaco and Sridharan, Sec. 3). Exactly what it does:

- **Belief.** A Bernoulli belief over every ground basic fluent of the domain (no
  relevance: all of them, for every action), and a most likely state: a complete
  state of the domain, at first the scenario's initial state as the domain's
  first answer set completes it (what the scenario leaves open is taken from that
  answer set; the agent reasons with no defaults and no CR rules of its own). An
  atom's belief starts at ``prior_confidence`` (0.95) if the state has it, else at
  its complement.
- **Model.** One step of the domain's own transition (``SimulatedWorld.successor``,
  a second, noise-free copy of the domain): which actions are executable in the
  most likely state and the state each leads to. No ASP planning, no history, no
  diagnosis.
- **Choice.** Every ground agent action executable in the most likely state is
  scored by a distance of its successor to the goal (below); among the actions
  whose successor was not visited before (all of them, if none), the lowest score
  wins, ties going to the first in alphabetical order. The goal is read from the scenario's goal rules: each rule
  is a conjunction of literals (with variables bound over their sorts' objects);
  the score is the least, over rules and bindings, of the sum over its literals
  of: 0 if it holds; for an unmet ``has_location(X, L)`` (moves are counted as
  the shortest path over ``connected`` on the map, doors open or not): if the
  robot carries X, the moves from X's place to L; if X can be carried (some
  ``in_hand(_, X)`` atom exists), the moves from the robot to X and from X to L,
  plus 2 (pickup, putdown); else (a person) the moves from the robot to X, plus 2
  (search, seat); 1 for any other unmet literal. The heuristic knows the
  restaurant's vocabulary (``has_location``, ``in_hand``, ``connected``,
  ``belongs``); in another domain only the count of unmet literals guides it.
- **Acting.** The chosen action is executed; the belief of every atom the model
  says it changes is predicted as the mixed agent predicts it (``p_success``);
  then the agent looks for every basic atom at once, each look updating every
  belief by Bayes' rule, until the changed atoms are decided (the same
  ``confidence``, after ``min_looks``) or ``looks`` looks were made. The most likely
  state becomes the model's successor if the changed atoms are believed to have
  their new values (on average above one half), else stays as it was (the action
  failed); then every atom whose belief contradicts that state at the commit
  threshold is flipped, where the domain accepts the state that results (a door
  seen locked is locked).
- **Stop** when the goal holds in the most likely state (``reached``), when no
  action is executable (``no-plan``), or at the step budget.
"""

from __future__ import annotations

import time
from collections import deque
from dataclasses import dataclass, field
from itertools import product

import clingo
import clingo.ast

from alc import guard
from alc.names import HOLDS
from alc.runtime.agent import GREEDY, NO_PLAN, REACHED, Agent, Decision, Emit
from alc.runtime.goal import goal_holds
from alc.runtime.belief import bayes
from alc.runtime.interface import World
from alc.runtime.world import SimulatedWorld, WorldConfig


@dataclass(frozen=True)
class _Literal:
    fluent: str
    args: tuple[str, ...]      # constants, or variables (capitalised)
    positive: bool


@dataclass
class GreedyAgent(Agent):
    """The ``prob`` policy (see the module docstring). It keeps Agent's counts,
    history of actions (for the journal) and settings."""

    policy: str = GREEDY
    state: frozenset[str] = field(init=False, default=frozenset())
    belief: dict[str, float] = field(init=False, default_factory=dict)
    visited: set[frozenset[str]] = field(init=False, default_factory=set)

    def __post_init__(self):
        super().__post_init__()
        self.model = SimulatedWorld(self.artifact, WorldConfig(), seed=0)
        self.state = self.model.state
        self.atoms = sorted(self.model.basic_atoms)
        # The calibration's prior confidence (every family has the one of its fluent).
        confidence = next((f.prior_confidence for schema in self.artifact.schemas.values()
                           for f in schema.families), 0.95)
        self.belief = {atom: confidence if atom in self.state else 1 - confidence for atom in self.atoms}
        self.visited = {self.state}
        self.goals = _goal_rules(self.history.programs()[1])
        self.places, self.graph = _map(self.model.statics)
        self.members = {sort: self.artifact.signature.members(sort) for sort in self.artifact.signature.sorts}

    # --- choosing ---------------------------------------------------------------------

    def decide(self, emit: Emit, undo: bool = True) -> Decision:
        started = time.perf_counter()
        try:
            if goal_holds(self.artifact, self.state, self.model.statics, self.history):
                return Decision(outcome=REACHED, message="the goal holds in the most likely state")
            scored = []
            for action in self._actions():
                successor = self.model.successor(self.state, [action])
                if successor is None:
                    continue
                scored.append((successor in self.visited, self._distance(successor), action))
            if not scored:
                return Decision(outcome=NO_PLAN, message="no action is executable in the most likely state")
            scored.sort()
            _, distance, action = scored[0]
            emit("choose", {"action": action, "distance": distance, "candidates": len(scored)})
            self.metrics.plans += 1
            return Decision(action)
        finally:
            self.metrics.planning_seconds += time.perf_counter() - started

    def _actions(self) -> list[str]:
        actions = []
        for name, predicate in sorted(self.artifact.signature.actions.items()):
            if predicate.kind != "agent":
                continue
            domains = [sorted(self.members.get(sort, ())) for sort in predicate.args]
            actions += [f"{name}({','.join(args)})" if args else name for args in product(*domains)]
        return actions

    def _distance(self, state: frozenset[str]) -> float:
        best = float("inf")
        for rule in self.goals:
            for binding in self._bindings(rule):
                best = min(best, sum(self._cost(literal, binding, state) for literal in rule))
        return best

    def _bindings(self, rule: list[_Literal]):
        variables = sorted({a for literal in rule for a in literal.args if a[:1].isupper() or a[:1] == "_"})
        if not variables:
            yield {}
            return
        values = sorted(self.places) or [""]
        for chosen in product(values, repeat=len(variables)):
            yield dict(zip(variables, chosen))

    def _cost(self, literal: _Literal, binding: dict[str, str], state: frozenset[str]) -> float:
        args = [binding.get(a, a) for a in literal.args]
        atom = f"{literal.fluent}({','.join(args)})" if args else literal.fluent
        if (atom in state) == literal.positive:
            return 0
        if literal.fluent == "has_location" and literal.positive and len(args) == 2:
            thing, target = args
            robot = next((a.split("(", 1)[1].split(",")[0] for a in sorted(state)
                          if a.startswith("in_hand(") and a.endswith(f",{thing})")), None)
            here = self._place(robot or thing, state)
            goal_places = [p for p in self.places if p == target or _belongs(self.model.statics, p, target)]
            to_goal = min((self._path(here, p) for p in goal_places), default=1)
            if robot is not None:                   # carried: take it there
                return to_goal
            robot_here = self._place(self._robot(state), state)
            if not any(a.startswith("in_hand(") and a.endswith(f",{thing})") for a in self.atoms):
                # It cannot be carried (a person): reach it, then act on it (search, seat).
                return self._path(robot_here, here) + 2
            return self._path(robot_here, here) + to_goal + 2   # fetch it: reach, pick up, carry, put down
        return 1

    def _robot(self, state: frozenset[str]) -> str:
        robots = sorted(self.members.get("robot", ()))
        return robots[0] if robots else ""

    def _place(self, thing: str, state: frozenset[str]) -> str | None:
        for place in self.places:
            if f"has_location({thing},{place})" in state:
                return place
        return None

    def _path(self, start: str | None, end: str | None) -> float:
        if start is None or end is None:
            return len(self.places)
        if start == end:
            return 0
        seen, queue = {start}, deque([(start, 0)])
        while queue:
            node, length = queue.popleft()
            for neighbour in self.graph.get(node, ()):
                if neighbour == end:
                    return length + 1
                if neighbour not in seen:
                    seen.add(neighbour)
                    queue.append((neighbour, length + 1))
        return len(self.places)

    # --- acting -----------------------------------------------------------------------

    def act(self, action: str, world: World, emit: Emit, truth=None) -> None:
        predicted = self.model.successor(self.state, [action])
        started = time.perf_counter()
        changed = sorted((predicted ^ self.state) & set(self.atoms)) if predicted is not None else []
        success = self.artifact.schema(action).p_success if action.split("(")[0] in self.artifact.schemas else 0.8
        for atom in changed:
            expected = 1.0 if atom in predicted else 0.0
            self.belief[atom] = success * expected + (1 - success) * self.belief[atom]
        self.metrics.belief_seconds += time.perf_counter() - started
        self.metrics.actions += 1
        self._execute(action, world, emit, 1)
        for look in range(1, self.looks + 1):
            looked = self._look(world, self.atoms)
            started = time.perf_counter()
            self._update(looked)
            self.metrics.belief_seconds += time.perf_counter() - started
            if look >= self.min_looks and all(max(self.belief[a], 1 - self.belief[a]) >= self.confidence
                                              for a in changed):
                break
        emit("belief", {"action": action, "attempt": 1, "looks": look,
                        "expected": {a: round(self.belief[a] if a in predicted else 1 - self.belief[a], 4)
                                     for a in changed}})
        agreement = [self.belief[a] if a in predicted else 1 - self.belief[a] for a in changed]
        if predicted is not None and (not agreement or sum(agreement) / len(agreement) > 0.5):
            self.state = predicted
        self._flip(emit)
        self.visited.add(self.state)
        self.history.act(action, ())

    def _flip(self, emit: Emit) -> None:
        """Atoms whose belief contradicts the most likely state at the threshold
        are flipped, one at a time, where the domain accepts the result."""
        for atom in self.atoms:
            p = self.belief[atom]
            if (atom in self.state and 1 - p >= self.threshold) or (atom not in self.state and p >= self.threshold):
                flipped = self.state ^ {atom}
                accepted = self.model.successor(flipped)
                if accepted is not None:
                    self.state = accepted
                    emit("revise", {"atom": atom, "value": atom in accepted})

    def to_json(self) -> dict:
        return {**super().to_json(), "most_likely": sorted(self.state), "belief": self.belief,
                "visited": sorted(sorted(v) for v in self.visited)}

    def from_json(self, state: dict) -> None:
        super().from_json(state)
        self.state = frozenset(state["most_likely"])
        self.belief = {str(k): float(v) for k, v in state["belief"].items()}
        self.visited = {frozenset(v) for v in state["visited"]}

    def perceive(self, world: World, emit: Emit, truth=None) -> None:
        """A scene is read like any other atoms: once, updating the belief."""
        self._update(world.scene())

    def _update(self, looked) -> None:
        """Bayes' rule (Eq. 9) on every believed atom the look reports."""
        for atom, seen in looked.seen.items():
            if atom in self.belief:
                hit, alarm = self.artifact.observation(atom.split("(", 1)[0])
                self.belief[atom] = bayes(self.belief[atom], seen, hit, alarm)


def _goal_rules(scenario: str) -> list[list[_Literal]]:
    """The scenario's goal statements as conjunctions of fluent literals: the
    bodies of its rules for ``alc_goal``."""
    rules: list[list[_Literal]] = []

    def read(statement) -> None:
        if statement.ast_type != clingo.ast.ASTType.Rule:
            return
        head = statement.head
        if head.ast_type != clingo.ast.ASTType.Literal or not str(head.atom).startswith("alc_goal("):
            return
        literals = []
        for item in statement.body:
            if item.ast_type != clingo.ast.ASTType.Literal or item.atom.ast_type != clingo.ast.ASTType.SymbolicAtom:
                continue
            symbol = item.atom.symbol
            if symbol.ast_type != clingo.ast.ASTType.Function or not symbol.name.startswith(HOLDS):
                continue
            args = tuple(str(a) for a in symbol.arguments[:-1])
            literals.append(_Literal(symbol.name[len(HOLDS):], args, item.sign == clingo.ast.Sign.NoSign))
        rules.append(literals)

    guard.check(scenario)   # before clingo's parser, which would read an #include's file
    clingo.ast.parse_string(scenario, read)
    return rules


def _map(statics: frozenset[str]) -> tuple[list[str], dict[str, list[str]]]:
    """The places (what ``connected`` joins) and their neighbours."""
    graph: dict[str, list[str]] = {}
    for atom in sorted(statics):
        if atom.startswith("connected("):
            a, b = atom[len("connected("):-1].split(",")
            graph.setdefault(a, []).append(b)
    return sorted(graph), graph


def _belongs(statics: frozenset[str], place: str, region: str) -> bool:
    return f"belongs({place},{region})" in statics
