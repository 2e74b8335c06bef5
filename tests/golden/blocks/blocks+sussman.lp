% Compiled by alc 0.1.0 from blocks.al (sha256 068e6fbc708f417040ad78bb158dfff93cd59336864565425b6cc2133af1e239).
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
% blocks.al:20:3: block
thing(X) :- block(X).
% blocks.al:20:10: table
thing(X) :- table(X).
% blocks.al:23:3: tab : table.
table(tab).

#program signature.
% --- fluents and actions: every ground one, for a reader that lists them (the laws
% range over sorts and never read these: at a thousand places, things times places
% would be most of base); ground it beside base to read fluent/2 and action/2
% blocks.al:26:9: on
fluent(basic, on(X1, X2)) :- block(X1), thing(X2).
% blocks.al:27:11: covered
fluent(defined, covered(X1)) :- thing(X1).
% blocks.al:30:9: put
action(agent, put(X1, X2)) :- block(X1), thing(X2).

#program base.
% --- statics


% --- defaults, consistency-restoring rules and constraints on statics

% --- agent actions that no state makes executable (executability conditions on
% statics alone): left out of the planning choice
% blocks.al:47:3: impossible put(B, B).
alc_never_put(B, B) :- block(B), thing(B).

#program step(alc_t).

step(alc_t).

% --- state constraints at step t
% blocks.al:37:3: -on(B, L2) if on(B, L1), L1 != L2.
:- block(B), #count { L1 : alc_holds_on(B, L1, alc_t) } > 1.
% blocks.al:39:3: -on(B2, X) if on(B1, X), B1 != B2, block(X).
:- block(X), #count { B1 : alc_holds_on(B1, X, alc_t) } > 1.
% blocks.al:42:3: covered(X) if on(B, X), block(X).
alc_holds_covered(X, alc_t) :- alc_holds_on(_, X, alc_t), block(X).

% --- constraints: `false if ...`

% --- causal laws: effects of the actions at t-1
% blocks.al:34:3: put(B, L) causes on(B, L).
alc_holds_on(B, L, alc_t) :- alc_occurs_put(B, L, alc_t-1), alc_t > 0.

% --- inertia for basic fluents. Falsity is absence after step 0: a fluent is false
% at t when it does not hold, and -holds(F, t) is a falsity that a law causes.
% blocks.al:37:3: -on(B, L2) if on(B, L1), L1 != L2.
alc_moved_0(B, alc_t) :- alc_occurs_put(B, _, alc_t-1), alc_t > 0.
% blocks.al:39:3: -on(B2, X) if on(B1, X), B1 != B2, block(X).
alc_moved_1(L, alc_t) :- alc_occurs_put(_, L, alc_t-1), block(L), alc_t > 0.
% blocks.al:26:9: on
alc_holds_on(X1, X2, alc_t) :- alc_holds_on(X1, X2, alc_t-1); not -alc_holds_on(X1, X2, alc_t); not alc_moved_0(X1, alc_t); not alc_moved_1(X2, alc_t); alc_t > 0.

% --- executability conditions
% blocks.al:45:3: impossible put(B, L) if covered(B).
:- alc_occurs_put(B, _, alc_t-1), alc_holds_covered(B, alc_t-1), alc_t > 0.
% blocks.al:46:3: impossible put(B, L) if covered(L).
:- alc_occurs_put(_, L, alc_t-1), alc_holds_covered(L, alc_t-1), alc_t > 0.
% blocks.al:47:3: impossible put(B, B).
:- alc_occurs_put(B, B, alc_t-1), alc_t > 0.
% blocks.al:48:3: impossible put(B, L) if on(B, L).
:- alc_occurs_put(B, L, alc_t-1), alc_holds_on(B, L, alc_t-1), alc_t > 0.


#program initial(alc_t).
% The initial state, grounded with step(0) only (for t = 0): what is observed holds;
% defaults fill in what is not; awareness gives every other basic fluent a value.
% --- closed world for defined fluents, for the defaults and CR rules on the initial
% state (the laws read a defined fluent's falsity as absence)
% blocks.al:27:11: covered
-alc_holds_covered(X1, alc_t) :- thing(X1), not alc_holds_covered(X1, alc_t), alc_t = 0.
% --- observations
% blocks.al:26:9: on
alc_holds_on(X1, X2, alc_t) :- obs(on(X1, X2), true, alc_t), block(X1), thing(X2), alc_t = 0.
-alc_holds_on(X1, X2, alc_t) :- obs(on(X1, X2), false, alc_t), block(X1), thing(X2), alc_t = 0.
% --- defaults and consistency-restoring rules on the initial state

% --- awareness
alc_observed(F, alc_t) :- obs(F, V, alc_t), alc_t = 0.
% what a uniqueness law makes false at step 0: the other values of an observed one
% (known, so that awareness leaves them alone) and, for a keyed law, of the one that holds
% what is known at step 0: observed, or following from what is
alc_known(F, alc_t) :- obs(F, true, alc_t), alc_t = 0.
% blocks.al:42:3: covered(X) if on(B, X), block(X).
alc_known(covered(X), alc_t) :- alc_known(on(_, X), alc_t), block(X), alc_t = 0.
% blocks.al:37:3: -on(B, L2) if on(B, L1), L1 != L2.
alc_settled_0(B, alc_t) :- alc_known(on(B, L1), alc_t), thing(L1), alc_t = 0.
alc_unique_0(B, alc_t) :- alc_holds_on(B, L1, alc_t), alc_t = 0.
-alc_holds_on(B, L2, alc_t) :- alc_unique_0(B, alc_t), thing(L2), not alc_settled_0(B, alc_t), not alc_holds_on(B, L2, alc_t), alc_t = 0.
% blocks.al:39:3: -on(B2, X) if on(B1, X), B1 != B2, block(X).
alc_settled_1(X, alc_t) :- alc_known(on(B1, X), alc_t), block(B1), block(X), alc_t = 0.
alc_unique_1(X, alc_t) :- alc_holds_on(B1, X, alc_t), block(X), alc_t = 0.
-alc_holds_on(B2, X, alc_t) :- alc_unique_1(X, alc_t), block(B2), not alc_settled_1(X, alc_t), not alc_holds_on(B2, X, alc_t), alc_t = 0.
% blocks.al:26:9: on
alc_unsettled_0(X1, alc_t) :- block(X1), not alc_settled_0(X1, alc_t), alc_t = 0.
alc_unsettled_1(X2, alc_t) :- thing(X2), not alc_settled_1(X2, alc_t), alc_t = 0.
alc_aware_on_1(X1, X2, alc_t) :- alc_unsettled_0(X1, alc_t), thing(X2), alc_t = 0.
alc_holds_on(X1, X2, alc_t) | -alc_holds_on(X1, X2, alc_t) :- alc_aware_on_1(X1, X2, alc_t), not alc_defaulted(on(X1, X2)), not alc_observed(on(X1, X2), alc_t), alc_t = 0.
alc_aware_on_2(X1, X2, alc_t) :- alc_unsettled_1(X2, alc_t), block(X1), alc_t = 0.
alc_holds_on(X1, X2, alc_t) | -alc_holds_on(X1, X2, alc_t) :- alc_aware_on_2(X1, X2, alc_t), not alc_defaulted(on(X1, X2)), not alc_observed(on(X1, X2), alc_t), alc_t = 0.

#program history(alc_t).
% The history at step t: what happened at t-1 occurred; observations are reality
% checks. Grounded for every step that has records; a planner may leave it out
% after the current step, where there are none.
% blocks.al:26:9: on
:- obs(on(X1, X2), true, alc_t), not alc_holds_on(X1, X2, alc_t).
:- obs(on(X1, X2), false, alc_t), alc_holds_on(X1, X2, alc_t).
% blocks.al:27:11: covered
:- obs(covered(X1), true, alc_t), not alc_holds_covered(X1, alc_t).
:- obs(covered(X1), false, alc_t), alc_holds_covered(X1, alc_t).

% blocks.al:30:9: put
alc_occurs_put(X1, X2, alc_t-1) :- hpd(put(X1, X2), alc_t-1), alc_t > 0.

#program sequential(alc_t).
% planning: agent actions from the current step on, until the goal holds, one at
% each step (an idle step leaves the state as it is, so a shortest plan has none);
% none while the external alc_settling is true, so that a planner can settle the
% history with later steps already ground
#external alc_settling.
1 { alc_occurs_put(X1, X2, alc_t-1) : block(X1), thing(X2), not alc_never_put(X1, X2) } 1 :- alc_now(N), alc_t-1 >= N, not goal(alc_t-1), not alc_settling.

#program concurrent(alc_t).
% planning: agent actions from the current step on, until the goal holds, any
% nonempty set of them at each step (none while alc_settling is true)
#external alc_settling.
1 { alc_occurs_put(X1, X2, alc_t-1) : block(X1), thing(X2), not alc_never_put(X1, X2) } :- alc_now(N), alc_t-1 >= N, not goal(alc_t-1), not alc_settling.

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

#program subset(alc_t).
% CR rules: subset-minimal applications, as in CR-Prolog

#program check(alc_t).
#external query(alc_t).
success(alc_t) :- goal(alc_t).
:- query(alc_t), not success(alc_t).

#program interface(alc_t).
% holds/2 and -holds/2 from each fluent's predicate, occurs/2 and -occurs/2 (the
% closed world for actions) from each action's, for the readers of an answer set
% (query, the runtime); the planner, explain and lint do not ground this part.
% blocks.al:26:9: on
holds(on(X1, X2), alc_t) :- alc_holds_on(X1, X2, alc_t).
-holds(on(X1, X2), alc_t) :- -alc_holds_on(X1, X2, alc_t).
% blocks.al:27:11: covered
holds(covered(X1), alc_t) :- alc_holds_covered(X1, alc_t).
-holds(covered(X1), alc_t) :- thing(X1), not alc_holds_covered(X1, alc_t).

% blocks.al:30:9: put
occurs(put(X1, X2), alc_t-1) :- alc_occurs_put(X1, X2, alc_t-1), alc_t > 0.
-occurs(put(X1, X2), alc_t-1) :- block(X1), thing(X2), not alc_occurs_put(X1, X2, alc_t-1), alc_t > 0.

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
% blocks.al:45:3: impossible put(B, L) if covered(B).
alc_condition(covered(B), alc_t-1) :- occurs(put(B, L), alc_t-1), holds(covered(B), alc_t-1), block(B), thing(L), alc_t > 0.
% blocks.al:46:3: impossible put(B, L) if covered(L).
alc_condition(covered(L), alc_t-1) :- occurs(put(B, L), alc_t-1), holds(covered(L), alc_t-1), block(B), thing(L), alc_t > 0.
% blocks.al:48:3: impossible put(B, L) if on(B, L).
alc_condition(on(B, L), alc_t-1) :- occurs(put(B, L), alc_t-1), holds(on(B, L), alc_t-1), block(B), thing(L), alc_t > 0.

alc_mentioned(F, alc_t-1) :- alc_condition(F, alc_t-1).

% --- (1) the constants of the actions
% the constants of put
alc_relevant_object(X1, alc_t-1) :- occurs(put(X1, X2), alc_t-1), alc_t > 0.
alc_relevant_object(X2, alc_t-1) :- occurs(put(X1, X2), alc_t-1), alc_t > 0.

% --- the arguments of mentioned fluents are relevant; a fluent is relevant when all its arguments are
% the arguments of covered
alc_relevant_object(X1, alc_t-1) :- alc_mentioned(covered(X1), alc_t-1).
alc_relevant_fluent(covered(X1), alc_t-1) :- alc_relevant_object(X1, alc_t-1), thing(X1).
% the arguments of on
alc_relevant_object(X1, alc_t-1) :- alc_mentioned(on(X1, X2), alc_t-1).
alc_relevant_object(X2, alc_t-1) :- alc_mentioned(on(X1, X2), alc_t-1).
alc_relevant_fluent(on(X1, X2), alc_t-1) :- alc_relevant_object(X1, alc_t-1), alc_relevant_object(X2, alc_t-1), block(X1), thing(X2).


#program state(alc_t).
% A state given from outside (a runtime's own estimate) as facts holds(F, t) for
% its true basic fluents: the state constraints with a positive head complete
% it, and every fluent not derived true is false. Ground it, not step(t), to ask
% what is relevant between two such states; the planner never grounds it.

step(alc_t).
% blocks.al:42:3: covered(X) if on(B, X), block(X).
holds(covered(X), alc_t) :- holds(on(_, X), alc_t), block(X).

% --- false: the negative literals the constraints above use

% Compiled by alc 0.1.0 from sussman.al (sha256 a18f6c240053660e98fe21c76a9d1b94986aae9a44d8c7f0a60a16dd8c176d8f), a scenario of blocks.al.
% Load it with the domain's program; the history runs up to step 0.

#program base.

alc_now(0).

% --- objects and static facts of the scenario
% sussman.al:6:3: a, b, c : block.
block(a;b;c).



% --- defaults and consistency-restoring rules of the scenario

% --- history: initial facts are observations at step 0
% sussman.al:9:3: on(c, a).
obs(on(c, a), true, 0).
% sussman.al:10:3: on(a, tab).
obs(on(a, tab), true, 0).
% sussman.al:11:3: on(b, tab).
obs(on(b, tab), true, 0).

#program initial(alc_t).


#program step(alc_t).

% --- the goal
% sussman.al:14:3: on(a, b), on(b, c).
alc_goal(1, alc_t) :- alc_holds_on(a, b, alc_t), alc_holds_on(b, c, alc_t).
% the goal: every goal statement holds
goal(alc_t) :- alc_goal(1, alc_t).


#program cardinality(alc_t).

#program subset(alc_t).

