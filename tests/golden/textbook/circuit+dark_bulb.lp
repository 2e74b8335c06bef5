% Compiled by alc 0.1.0 from circuit.al (sha256 bf9015a01b84f34fa760e8291d1b250ffa287f7ef709f45f5a3b658600d4e2b6).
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
% circuit.al:10:3: s1 : switch.
switch(s1).
% circuit.al:11:3: b1 : bulb.
bulb(b1).

#program signature.
% --- fluents and actions: every ground one, for a reader that lists them (the laws
% range over sorts and never read these: at a thousand places, things times places
% would be most of base); ground it beside base to read fluent/2 and action/2
% circuit.al:14:9: closed
fluent(basic, closed(X1)) :- switch(X1).
% circuit.al:15:9: broken
fluent(basic, broken(X1)) :- bulb(X1).
% circuit.al:16:9: power_on
fluent(basic, power_on).
% circuit.al:17:11: lit
fluent(defined, lit(X1)) :- bulb(X1).
% circuit.al:20:9: close
action(agent, close(X1)) :- switch(X1).
% circuit.al:21:9: replace
action(agent, replace(X1)) :- bulb(X1).
% circuit.al:22:13: break
action(exogenous, break(X1)) :- bulb(X1).
% circuit.al:23:13: power_failure
action(exogenous, power_failure).

#program base.
% --- statics


% --- defaults, consistency-restoring rules and constraints on statics

#program step(alc_t).

step(alc_t).

% --- state constraints at step t
% circuit.al:30:3: lit(B) if closed(S), -broken(B), power_on.
alc_holds_lit(B, alc_t) :- alc_holds_closed(_, alc_t), not alc_holds_broken(B, alc_t), alc_holds_power_on(alc_t), bulb(B).

% --- constraints: `false if ...`

% --- causal laws: effects of the actions at t-1
% circuit.al:26:3: close(S) causes closed(S).
alc_holds_closed(S, alc_t) :- alc_occurs_close(S, alc_t-1), alc_t > 0.
% circuit.al:27:3: replace(B) causes -broken(B).
-alc_holds_broken(B, alc_t) :- alc_occurs_replace(B, alc_t-1), alc_t > 0.
% circuit.al:28:3: break(B) causes broken(B).
alc_holds_broken(B, alc_t) :- alc_occurs_break(B, alc_t-1), alc_t > 0.
% circuit.al:29:3: power_failure causes -power_on.
-alc_holds_power_on(alc_t) :- alc_occurs_power_failure(alc_t-1), alc_t > 0.

% --- inertia for basic fluents. Falsity is absence after step 0: a fluent is false
% at t when it does not hold, and -holds(F, t) is a falsity that a law causes.
% circuit.al:14:9: closed
alc_holds_closed(X1, alc_t) :- alc_holds_closed(X1, alc_t-1); not -alc_holds_closed(X1, alc_t); alc_t > 0.
% circuit.al:15:9: broken
alc_holds_broken(X1, alc_t) :- alc_holds_broken(X1, alc_t-1); not -alc_holds_broken(X1, alc_t); alc_t > 0.
% circuit.al:16:9: power_on
alc_holds_power_on(alc_t) :- alc_holds_power_on(alc_t-1); not -alc_holds_power_on(alc_t); alc_t > 0.

% --- executability conditions
% circuit.al:31:3: impossible close(S) if closed(S).
:- alc_occurs_close(S, alc_t-1), alc_holds_closed(S, alc_t-1), alc_t > 0.
% circuit.al:32:3: impossible replace(B) if -broken(B).
:- alc_occurs_replace(B, alc_t-1), not alc_holds_broken(B, alc_t-1), alc_t > 0.

% --- explanations: exogenous actions that occurred with no record of them
% circuit.al:22:13: break
expl(break(X1), alc_t-1) :- alc_occurs_break(X1, alc_t-1), not hpd(break(X1), alc_t-1), alc_t > 0.
% circuit.al:23:13: power_failure
expl(power_failure, alc_t-1) :- alc_occurs_power_failure(alc_t-1), not hpd(power_failure, alc_t-1), alc_t > 0.

#program initial(alc_t).
% The initial state, grounded with step(0) only (for t = 0): what is observed holds;
% defaults fill in what is not; awareness gives every other basic fluent a value.
% --- closed world for defined fluents, for the defaults and CR rules on the initial
% state (the laws read a defined fluent's falsity as absence)
% circuit.al:17:11: lit
-alc_holds_lit(X1, alc_t) :- bulb(X1), not alc_holds_lit(X1, alc_t), alc_t = 0.
% --- observations
% circuit.al:14:9: closed
alc_holds_closed(X1, alc_t) :- obs(closed(X1), true, alc_t), switch(X1), alc_t = 0.
-alc_holds_closed(X1, alc_t) :- obs(closed(X1), false, alc_t), switch(X1), alc_t = 0.
% circuit.al:15:9: broken
alc_holds_broken(X1, alc_t) :- obs(broken(X1), true, alc_t), bulb(X1), alc_t = 0.
-alc_holds_broken(X1, alc_t) :- obs(broken(X1), false, alc_t), bulb(X1), alc_t = 0.
% circuit.al:16:9: power_on
alc_holds_power_on(alc_t) :- obs(power_on, true, alc_t), alc_t = 0.
-alc_holds_power_on(alc_t) :- obs(power_on, false, alc_t), alc_t = 0.
% --- defaults and consistency-restoring rules on the initial state

% --- awareness
alc_observed(F, alc_t) :- obs(F, V, alc_t), alc_t = 0.
% circuit.al:14:9: closed
alc_holds_closed(X1, alc_t) | -alc_holds_closed(X1, alc_t) :- switch(X1), not alc_defaulted(closed(X1)), not alc_observed(closed(X1), alc_t), alc_t = 0.
% circuit.al:15:9: broken
alc_holds_broken(X1, alc_t) | -alc_holds_broken(X1, alc_t) :- bulb(X1), not alc_defaulted(broken(X1)), not alc_observed(broken(X1), alc_t), alc_t = 0.
% circuit.al:16:9: power_on
alc_holds_power_on(alc_t) | -alc_holds_power_on(alc_t) :- not alc_defaulted(power_on), not alc_observed(power_on, alc_t), alc_t = 0.

#program history(alc_t).
% The history at step t: what happened at t-1 occurred; observations are reality
% checks. Grounded for every step that has records; a planner may leave it out
% after the current step, where there are none.
% circuit.al:14:9: closed
:- obs(closed(X1), true, alc_t), not alc_holds_closed(X1, alc_t).
:- obs(closed(X1), false, alc_t), alc_holds_closed(X1, alc_t).
% circuit.al:15:9: broken
:- obs(broken(X1), true, alc_t), not alc_holds_broken(X1, alc_t).
:- obs(broken(X1), false, alc_t), alc_holds_broken(X1, alc_t).
% circuit.al:16:9: power_on
:- obs(power_on, true, alc_t), not alc_holds_power_on(alc_t).
:- obs(power_on, false, alc_t), alc_holds_power_on(alc_t).
% circuit.al:17:11: lit
:- obs(lit(X1), true, alc_t), not alc_holds_lit(X1, alc_t).
:- obs(lit(X1), false, alc_t), alc_holds_lit(X1, alc_t).

% circuit.al:20:9: close
alc_occurs_close(X1, alc_t-1) :- hpd(close(X1), alc_t-1), alc_t > 0.
% circuit.al:21:9: replace
alc_occurs_replace(X1, alc_t-1) :- hpd(replace(X1), alc_t-1), alc_t > 0.
% circuit.al:22:13: break
alc_occurs_break(X1, alc_t-1) :- hpd(break(X1), alc_t-1), alc_t > 0.
% circuit.al:23:13: power_failure
alc_occurs_power_failure(alc_t-1) :- hpd(power_failure, alc_t-1), alc_t > 0.

#program sequential(alc_t).
% planning: agent actions from the current step on, until the goal holds, one at
% each step (an idle step leaves the state as it is, so a shortest plan has none);
% none while the external alc_settling is true, so that a planner can settle the
% history with later steps already ground
#external alc_settling.
1 { alc_occurs_close(X1, alc_t-1) : switch(X1);
  alc_occurs_replace(X1, alc_t-1) : bulb(X1), alc_holds_broken(X1, alc_t-1) } 1 :- alc_now(N), alc_t-1 >= N, not goal(alc_t-1), not alc_settling.

#program concurrent(alc_t).
% planning: agent actions from the current step on, until the goal holds, any
% nonempty set of them at each step (none while alc_settling is true)
#external alc_settling.
1 { alc_occurs_close(X1, alc_t-1) : switch(X1);
  alc_occurs_replace(X1, alc_t-1) : bulb(X1), alc_holds_broken(X1, alc_t-1) } :- alc_now(N), alc_t-1 >= N, not goal(alc_t-1), not alc_settling.

#program diagnose(alc_t).
% minimal explanations: a CR rule per exogenous action and step before the current one
% (none while the external alc_as_recorded is true: a solver may try the history
% as recorded first, and explain it in the same session only if it must)
#external alc_as_recorded.
% circuit.al:22:13: break
{ alc_appl(alc_exogenous(break(X1), alc_t-1)) } :- bulb(X1), alc_now(N), alc_t-1 < N, alc_t > 0, not alc_as_recorded.
alc_occurs_break(X1, alc_t-1) :- alc_appl(alc_exogenous(break(X1), alc_t-1)).
% circuit.al:23:13: power_failure
{ alc_appl(alc_exogenous(power_failure, alc_t-1)) } :- alc_now(N), alc_t-1 < N, alc_t > 0, not alc_as_recorded.
alc_occurs_power_failure(alc_t-1) :- alc_appl(alc_exogenous(power_failure, alc_t-1)).

#program diagnose_all(alc_t).
% every explanation: any exogenous actions before the current step (none while
% alc_as_recorded is true)
#external alc_as_recorded.
{ alc_occurs_break(X1, alc_t-1) : bulb(X1);
  alc_occurs_power_failure(alc_t-1) } :- alc_now(N), alc_t-1 < N, alc_t > 0, not alc_as_recorded.

#program cardinality(alc_t).
% CR rules: the fewest applications restore consistency (the paper's choice)
#minimize { 1@1, alc_exogenous(A, alc_t-1) : alc_appl(alc_exogenous(A, alc_t-1)) }.

#program subset(alc_t).
% CR rules: subset-minimal applications, as in CR-Prolog
% circuit.al:22:13: break
#heuristic alc_appl(alc_exogenous(break(X1), alc_t-1)) : bulb(X1), alc_t > 0. [1, false]
% circuit.al:23:13: power_failure
#heuristic alc_appl(alc_exogenous(power_failure, alc_t-1)) : alc_t > 0. [1, false]

#program check(alc_t).
#external query(alc_t).
success(alc_t) :- goal(alc_t).
:- query(alc_t), not success(alc_t).

#program interface(alc_t).
% holds/2 and -holds/2 from each fluent's predicate, occurs/2 and -occurs/2 (the
% closed world for actions) from each action's, for the readers of an answer set
% (query, the runtime); the planner, explain and lint do not ground this part.
% circuit.al:14:9: closed
holds(closed(X1), alc_t) :- alc_holds_closed(X1, alc_t).
-holds(closed(X1), alc_t) :- -alc_holds_closed(X1, alc_t).
% circuit.al:15:9: broken
holds(broken(X1), alc_t) :- alc_holds_broken(X1, alc_t).
-holds(broken(X1), alc_t) :- -alc_holds_broken(X1, alc_t).
% circuit.al:16:9: power_on
holds(power_on, alc_t) :- alc_holds_power_on(alc_t).
-holds(power_on, alc_t) :- -alc_holds_power_on(alc_t).
% circuit.al:17:11: lit
holds(lit(X1), alc_t) :- alc_holds_lit(X1, alc_t).
-holds(lit(X1), alc_t) :- bulb(X1), not alc_holds_lit(X1, alc_t).

% circuit.al:20:9: close
occurs(close(X1), alc_t-1) :- alc_occurs_close(X1, alc_t-1), alc_t > 0.
-occurs(close(X1), alc_t-1) :- switch(X1), not alc_occurs_close(X1, alc_t-1), alc_t > 0.
% circuit.al:21:9: replace
occurs(replace(X1), alc_t-1) :- alc_occurs_replace(X1, alc_t-1), alc_t > 0.
-occurs(replace(X1), alc_t-1) :- bulb(X1), not alc_occurs_replace(X1, alc_t-1), alc_t > 0.
% circuit.al:22:13: break
occurs(break(X1), alc_t-1) :- alc_occurs_break(X1, alc_t-1), alc_t > 0.
-occurs(break(X1), alc_t-1) :- bulb(X1), not alc_occurs_break(X1, alc_t-1), alc_t > 0.
% circuit.al:23:13: power_failure
occurs(power_failure, alc_t-1) :- alc_occurs_power_failure(alc_t-1), alc_t > 0.
-occurs(power_failure, alc_t-1) :- not alc_occurs_power_failure(alc_t-1), alc_t > 0.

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
% circuit.al:31:3: impossible close(S) if closed(S).
alc_condition(closed(S), alc_t-1) :- occurs(close(S), alc_t-1), holds(closed(S), alc_t-1), switch(S), alc_t > 0.
% circuit.al:32:3: impossible replace(B) if -broken(B).
alc_condition(broken(B), alc_t-1) :- occurs(replace(B), alc_t-1), not holds(broken(B), alc_t-1), bulb(B), alc_t > 0.

alc_mentioned(F, alc_t-1) :- alc_condition(F, alc_t-1).

% --- (1) the constants of the actions
% the constants of break
alc_relevant_object(X1, alc_t-1) :- occurs(break(X1), alc_t-1), alc_t > 0.
% the constants of close
alc_relevant_object(X1, alc_t-1) :- occurs(close(X1), alc_t-1), alc_t > 0.
% the constants of replace
alc_relevant_object(X1, alc_t-1) :- occurs(replace(X1), alc_t-1), alc_t > 0.

% --- the arguments of mentioned fluents are relevant; a fluent is relevant when all its arguments are
% the arguments of broken
alc_relevant_object(X1, alc_t-1) :- alc_mentioned(broken(X1), alc_t-1).
alc_relevant_fluent(broken(X1), alc_t-1) :- alc_relevant_object(X1, alc_t-1), bulb(X1).
% the arguments of closed
alc_relevant_object(X1, alc_t-1) :- alc_mentioned(closed(X1), alc_t-1).
alc_relevant_fluent(closed(X1), alc_t-1) :- alc_relevant_object(X1, alc_t-1), switch(X1).
% the arguments of lit
alc_relevant_object(X1, alc_t-1) :- alc_mentioned(lit(X1), alc_t-1).
alc_relevant_fluent(lit(X1), alc_t-1) :- alc_relevant_object(X1, alc_t-1), bulb(X1).
% the arguments of power_on
alc_relevant_fluent(power_on, alc_t-1) :- alc_transition(alc_t-1).


#program state(alc_t).
% A state given from outside (a runtime's own estimate) as facts holds(F, t) for
% its true basic fluents: the state constraints with a positive head complete
% it, and every fluent not derived true is false. Ground it, not step(t), to ask
% what is relevant between two such states; the planner never grounds it.

step(alc_t).
% circuit.al:30:3: lit(B) if closed(S), -broken(B), power_on.
holds(lit(B), alc_t) :- holds(closed(_), alc_t), -holds(broken(B), alc_t), holds(power_on, alc_t).

% --- false: the negative literals the constraints above use
% circuit.al:30:3: lit(B) if closed(S), -broken(B), power_on.
-holds(broken(B), alc_t) :- bulb(B), not holds(broken(B), alc_t).

% Compiled by alc 0.1.0 from dark_bulb.al (sha256 929b08dcdc189ebc1ff13561d0f51f8fcb5495d87b54965a55cf444d41090380), a scenario of circuit.al.
% Load it with the domain's program; the history runs up to step 1.

#program base.

alc_now(1).

% --- objects and static facts of the scenario



% --- defaults and consistency-restoring rules of the scenario

% --- history: initial facts are observations at step 0
% dark_bulb.al:6:3: -closed(s1).
obs(closed(s1), false, 0).
% dark_bulb.al:7:3: -broken(b1).
obs(broken(b1), false, 0).
% dark_bulb.al:8:3: power_on.
obs(power_on, true, 0).
% dark_bulb.al:12:3: obs(lit(b1), false, 1).
obs(lit(b1), false, 1).
% dark_bulb.al:11:3: hpd(close(s1), 0).
hpd(close(s1), 0).

#program initial(alc_t).


#program step(alc_t).

% --- the goal


#program cardinality(alc_t).

#program subset(alc_t).

