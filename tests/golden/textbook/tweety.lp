% Compiled by alc 0.1.0 from tweety.al (sha256 3c886afc9564b8abe08289b4fd49b7b427628a0912861bc9d33036562df2af5a).
% The Gelfond-Kahl translation of the AL system description, in multi-shot parts:
% ground base, then step(t), history(t) and check(t) for t = 0, 1, 2, ..., with
% initial(0) beside step(0) (the initial state), and interface(t) to read holds/2
% and occurs/2; assign query(t) true to ask for the goal at horizon t.
% Consistency-restoring rules are minimised by cardinality(t), or kept
% subset-minimal by subset(t) with --heuristic=Domain --enum-mode=domRec;
% diagnose(t) explains the history by a minimal set of exogenous actions,
% diagnose_all(t) by every set that restores consistency.
% Each fluent f and action a has a predicate of its own, alc_holds_f(X.., t) and
% alc_occurs_a(X.., t-1), which the laws use (grounding scans a predicate's atoms
% for each rule that uses it); holds/2, -holds/2 and occurs/2 follow from them.

#program base.

% --- sorts, their hierarchy and objects
% tweety.al:12:3: tweety, sam, pat : animal.
animal(tweety;sam;pat).

#program signature.
% --- fluents and actions: every ground one, for a reader that lists them (the laws
% range over sorts and never read these: at a thousand places, things times places
% would be most of base); ground it beside base to read fluent/2 and action/2

#program base.
% --- statics
% tweety.al:20:3: bird(tweety).
bird(tweety).
% tweety.al:21:3: bird(sam).
bird(sam).
% tweety.al:22:3: bird(pat).
bird(pat).
% tweety.al:23:3: penguin(tweety).
penguin(tweety).
% tweety.al:24:3: -penguin(sam).
-penguin(sam).
% tweety.al:25:3: -flies(X) if penguin(X).
-flies(X) :- penguin(X).


% --- defaults, consistency-restoring rules and constraints on statics
% tweety.al:28:3: birds_fly: flies(X) if bird(X) unless penguin(X).
alc_body(birds_fly(X)) :- bird(X).
alc_ab(birds_fly(X)) :- alc_body(birds_fly(X)), not -penguin(X).
flies(X) :- alc_body(birds_fly(X)), not alc_ab(birds_fly(X)), not -flies(X).
{ alc_appl(birds_fly(X)) } :- alc_body(birds_fly(X)), not alc_ab(birds_fly(X)).
-flies(X) :- alc_appl(birds_fly(X)).

#program step(alc_t).

step(alc_t).

% --- state constraints at step t

% --- constraints: `false if ...`

% --- causal laws: effects of the actions at t-1

% --- inertia for basic fluents. Falsity is absence after step 0: a fluent is false
% at t when it does not hold, and -holds(F, t) is a falsity that a law causes.

% --- executability conditions


#program initial(alc_t).
% The initial state, grounded with step(0) only (for t = 0): what is observed holds;
% defaults fill in what is not; awareness gives every other basic fluent a value.
% --- closed world for defined fluents, for the defaults and CR rules on the initial
% state (the laws read a defined fluent's falsity as absence)
% --- observations
% --- defaults and consistency-restoring rules on the initial state

% --- awareness
alc_observed(F, alc_t) :- obs(F, V, alc_t), alc_t = 0.

#program history(alc_t).
% The history at step t: what happened at t-1 occurred; observations are reality
% checks. Grounded for every step that has records; a planner may leave it out
% after the current step, where there are none.


#program sequential(alc_t).
% planning: agent actions from the current step on, until the goal holds, one at
% each step (an idle step leaves the state as it is, so a shortest plan has none);
% none while the external alc_settling is true, so that a planner can settle the
% history with later steps already ground
#external alc_settling.
:- alc_now(N), alc_t-1 >= N, not goal(alc_t-1), not alc_settling.

#program concurrent(alc_t).
% planning: agent actions from the current step on, until the goal holds, any
% nonempty set of them at each step (none while alc_settling is true)
#external alc_settling.
:- alc_now(N), alc_t-1 >= N, not goal(alc_t-1), not alc_settling.

#program diagnose(alc_t).
% minimal explanations: a CR rule per exogenous action and step before the current one
% (none while the external alc_as_recorded is true: a solver may try the history
% as recorded first, and explain it in the same session only if it must)
#external alc_as_recorded.

#program diagnose_all(alc_t).
% every explanation: any exogenous actions before the current step (none while
% alc_as_recorded is true)
#external alc_as_recorded.

#program cardinality(alc_t).
% CR rules: the fewest applications restore consistency (the paper's choice)
#minimize { 1@1, alc_exogenous(A, alc_t-1) : alc_appl(alc_exogenous(A, alc_t-1)) }.
% tweety.al:28:3: birds_fly: flies(X) if bird(X) unless penguin(X).
#minimize { 1@1, birds_fly(X) : alc_appl(birds_fly(X)), alc_t = 0 }.

#program subset(alc_t).
% CR rules: subset-minimal applications, as in CR-Prolog
% tweety.al:28:3: birds_fly: flies(X) if bird(X) unless penguin(X).
#heuristic alc_appl(birds_fly(X)) : animal(X), alc_t = 0. [1, false]

#program check(alc_t).
#external query(alc_t).
success(alc_t) :- goal(alc_t).
:- query(alc_t), not success(alc_t).

#program interface(alc_t).
% holds/2 and -holds/2 from each fluent's predicate, occurs/2 and -occurs/2 (the
% closed world for actions) from each action's, for the readers of an answer set
% (query, the runtime); the planner, explain and lint do not ground this part.


#program relevance(alc_t).
% Ground relevance (REBA) of the transition from step t-1 to step t, for reading
% off an answer set: ground this part for t = 1..horizon after step(t). The
% planner never grounds it.

alc_transition(alc_t-1) :- step(alc_t), alc_t > 0.

% Every state is complete (awareness, inertia, closed world), so a fluent that
% does not hold is false: `not holds` is a lookup, where `-holds` with free
% arguments would make gringo index every false fluent, once per rule.

% --- (2) fluents whose value differs between the two states
alc_changed(F, alc_t-1) :- holds(F, alc_t-1), not holds(F, alc_t), alc_t > 0.
alc_changed(F, alc_t-1) :- holds(F, alc_t), not holds(F, alc_t-1), alc_t > 0.
alc_mentioned(F, alc_t-1) :- alc_changed(F, alc_t-1).

% --- (3) fluent literals of the executability conditions that hold before the action

alc_mentioned(F, alc_t-1) :- alc_condition(F, alc_t-1).

% --- (1) the constants of the actions

% --- the arguments of mentioned fluents are relevant; a fluent is relevant when all its arguments are


#program state(alc_t).
% A state given from outside (a runtime's own estimate) as facts holds(F, t) for
% its true basic fluents: the state constraints with a positive head complete
% it, and every fluent not derived true is false. Ground it, not step(t), to ask
% what is relevant between two such states; the planner never grounds it.

step(alc_t).

% --- false: the negative literals the constraints above use

