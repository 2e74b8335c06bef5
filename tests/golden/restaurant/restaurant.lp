% Compiled by alc 0.1.0 from restaurant.al (sha256 c23a8c791d5ac21aff68fba7f6931a9e148f98afe9acb384b3e872123c354df9).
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
% restaurant.al:37:3: animate
thing(X) :- animate(X).
% restaurant.al:40:9: area
location(X) :- area(X).
place(X) :- area(X).
% restaurant.al:43:10: chair
object(X) :- chair(X).
% restaurant.al:43:17: dish
object(X) :- dish(X).
% restaurant.al:40:15: door
location(X) :- door(X).
place(X) :- door(X).
% restaurant.al:40:21: floor
location(X) :- floor(X).
% restaurant.al:37:12: inanimate
thing(X) :- inanimate(X).
% restaurant.al:36:3: location
entity(X) :- location(X).
% restaurant.al:39:3: object
inanimate(X) :- object(X).
% restaurant.al:38:3: person
animate(X) :- person(X).
% restaurant.al:41:3: place
location(X) :- place(X).
% restaurant.al:38:11: robot
animate(X) :- robot(X).
% restaurant.al:40:3: room
location(X) :- room(X).
% restaurant.al:43:3: table
object(X) :- table(X).
% restaurant.al:36:13: thing
entity(X) :- thing(X).
% restaurant.al:47:3: wheel_count
wheel_count(0..4).
% restaurant.al:50:3: rob1 : robot.
robot(rob1).
% restaurant.al:51:3: p1 : person.
person(p1).
% restaurant.al:52:3: dining, kitchen : room.
room(dining;kitchen).
% restaurant.al:53:3: f1 : floor.
floor(f1).
% restaurant.al:54:3: a1, a2, a3, a4 : area.
area(a1;a2;a3;a4).
% restaurant.al:55:3: d2 : door.
door(d2).
% restaurant.al:56:3: t1, t2 : table.
table(t1;t2).
% restaurant.al:57:3: c1 : chair.
chair(c1).
% restaurant.al:58:3: ds1 : dish.
dish(ds1).
% restaurant.al:59:3: table, chair, dish, furniture : class.
class(table;chair;dish;furniture).
% restaurant.al:60:3: white, brown : color.
color(white;brown).
% restaurant.al:61:3: small, medium, large : size.
size(small;medium;large).

#program signature.
% --- fluents and actions: every ground one, for a reader that lists them (the laws
% range over sorts and never read these: at a thousand places, things times places
% would be most of base); ground it beside base to read fluent/2 and action/2
% restaurant.al:72:9: has_location
fluent(basic, has_location(X1, X2)) :- thing(X1), location(X2).
% restaurant.al:73:9: in_hand
fluent(basic, in_hand(X1, X2)) :- robot(X1), object(X2).
% restaurant.al:74:9: is_open
fluent(basic, is_open(X1)) :- door(X1).
% restaurant.al:75:9: locked
fluent(basic, locked(X1)) :- door(X1).
% restaurant.al:76:9: located
fluent(basic, located(X1, X2)) :- robot(X1), person(X2).
% restaurant.al:77:11: can_move
fluent(defined, can_move(X1, X2)) :- robot(X1), location(X2).
% restaurant.al:78:11: has_color
fluent(defined, has_color(X1, X2)) :- object(X1), color(X2).
% restaurant.al:79:11: has_size
fluent(defined, has_size(X1, X2)) :- object(X1), size(X2).
% restaurant.al:80:11: has_wheels
fluent(defined, has_wheels(X1, X2)) :- object(X1), wheel_count(X2).
% restaurant.al:83:9: move
action(agent, move(X1, X2)) :- robot(X1), location(X2).
% restaurant.al:84:9: pickup
action(agent, pickup(X1, X2)) :- robot(X1), object(X2).
% restaurant.al:85:9: putdown
action(agent, putdown(X1, X2)) :- robot(X1), object(X2).
% restaurant.al:86:9: open
action(agent, open(X1, X2)) :- robot(X1), door(X2).
% restaurant.al:87:9: seat_person
action(agent, seat_person(X1, X2, X3)) :- robot(X1), person(X2), table(X3).
% restaurant.al:88:9: search_person
action(agent, search_person(X1, X2)) :- robot(X1), area(X2).
% restaurant.al:89:9: ask_unlock
action(agent, ask_unlock(X1, X2)) :- robot(X1), door(X2).
% restaurant.al:90:13: lock
action(exogenous, lock(X1)) :- door(X1).
% restaurant.al:91:13: move_person
action(exogenous, move_person(X1, X2)) :- person(X1), area(X2).

#program base.
% --- statics
% restaurant.al:95:3: connected(a1, a2).
connected(a1, a2).
% restaurant.al:96:3: connected(a2, d2).
connected(a2, d2).
% restaurant.al:97:3: connected(d2, a3).
connected(d2, a3).
% restaurant.al:98:3: connected(a3, a4).
connected(a3, a4).
% restaurant.al:99:3: connected(X, Y) if connected(Y, X).
connected(X, Y) :- connected(Y, X).
% restaurant.al:100:3: belongs(a1, dining).
belongs(a1, dining).
% restaurant.al:101:3: belongs(a2, dining).
belongs(a2, dining).
% restaurant.al:102:3: belongs(a3, kitchen).
belongs(a3, kitchen).
% restaurant.al:103:3: belongs(a4, kitchen).
belongs(a4, kitchen).
% restaurant.al:104:3: belongs(dining, f1).
belongs(dining, f1).
% restaurant.al:105:3: belongs(kitchen, f1).
belongs(kitchen, f1).
% restaurant.al:106:3: belongs(X, Z) if belongs(X, Y), belongs(Y, Z).
belongs(X, Z) :- belongs(X, Y), belongs(Y, Z).
% restaurant.al:151:3: subclass(table, furniture).
subclass(table, furniture).
% restaurant.al:152:3: subclass(chair, furniture).
subclass(chair, furniture).
% restaurant.al:153:3: is_a(O, table) if table(O).
is_a(O, table) :- table(O).
% restaurant.al:154:3: is_a(O, chair) if chair(O).
is_a(O, chair) :- chair(O).
% restaurant.al:155:3: is_a(O, dish) if dish(O).
is_a(O, dish) :- dish(O).
% restaurant.al:156:3: member(O, C) if is_a(O, C).
member(O, C) :- is_a(O, C).
% restaurant.al:157:3: member(O, C2) if member(O, C1), subclass(C1, C2).
member(O, C2) :- member(O, C1), subclass(C1, C2).
% restaurant.al:158:3: class_known(O) if is_a(O, C).
class_known(O) :- is_a(O, C).

% closed world for the static class_known
-class_known(X1) :- object(X1), not class_known(X1).

% --- defaults, consistency-restoring rules and constraints on statics
% restaurant.al:168:3: false if object(O), -class_known(O).
:- object(O), -class_known(O).
% restaurant.al:169:3: classify: is_a(O, C) :+ object(O).
{ alc_appl(classify(O, C)) } :- object(O), class(C).
is_a(O, C) :- alc_appl(classify(O, C)).

#program step(alc_t).

step(alc_t).

% --- state constraints at step t
% restaurant.al:121:3: has_location(O, L) if has_location(R, L), in_hand(R, O).
alc_holds_has_location(O, L, alc_t) :- alc_holds_has_location(R, L, alc_t), alc_holds_in_hand(R, O, alc_t).
% restaurant.al:122:3: has_location(Th, L2) if has_location(Th, L1), belongs(L1, L2).
alc_holds_has_location(Th, L2, alc_t) :- alc_holds_has_location(Th, L1, alc_t), belongs(L1, L2).
% restaurant.al:123:3: -has_location(Th, L2) if has_location(Th, L1), place(L1), place(L2), L1 != L2.
alc_unique_2(Th, alc_t) :- alc_holds_has_location(Th, L1, alc_t), place(L1).
-alc_holds_has_location(Th, L2, alc_t) :- alc_unique_2(Th, alc_t), place(L2), not alc_settled_2(Th, alc_t), not alc_holds_has_location(Th, L2, alc_t), alc_t = 0.
-alc_holds_has_location(Th, L2, alc_t) :- alc_unique_2(Th, alc_t), alc_holds_has_location(Th, L2, alc_t-1), place(L2), not alc_holds_has_location(Th, L2, alc_t), alc_t > 0.
:- alc_unique_2(Th, alc_t), #count { L1 : alc_holds_has_location(Th, L1, alc_t), place(L1) } > 1.
% restaurant.al:124:3: -has_location(Th, R2) if has_location(Th, R1), room(R1), room(R2), R1 != R2.
alc_unique_3(Th, alc_t) :- alc_holds_has_location(Th, R1, alc_t), room(R1).
-alc_holds_has_location(Th, R2, alc_t) :- alc_unique_3(Th, alc_t), room(R2), not alc_settled_3(Th, alc_t), not alc_holds_has_location(Th, R2, alc_t), alc_t = 0.
-alc_holds_has_location(Th, R2, alc_t) :- alc_unique_3(Th, alc_t), alc_holds_has_location(Th, R2, alc_t-1), room(R2), not alc_holds_has_location(Th, R2, alc_t), alc_t > 0.
:- alc_unique_3(Th, alc_t), #count { R1 : alc_holds_has_location(Th, R1, alc_t), room(R1) } > 1.
% restaurant.al:125:3: -has_location(Th, F2) if has_location(Th, F1), floor(F1), floor(F2), F1 != F2.
alc_unique_4(Th, alc_t) :- alc_holds_has_location(Th, F1, alc_t), floor(F1).
-alc_holds_has_location(Th, F2, alc_t) :- alc_unique_4(Th, alc_t), floor(F2), not alc_settled_4(Th, alc_t), not alc_holds_has_location(Th, F2, alc_t), alc_t = 0.
-alc_holds_has_location(Th, F2, alc_t) :- alc_unique_4(Th, alc_t), alc_holds_has_location(Th, F2, alc_t-1), floor(F2), not alc_holds_has_location(Th, F2, alc_t), alc_t > 0.
:- alc_unique_4(Th, alc_t), #count { F1 : alc_holds_has_location(Th, F1, alc_t), floor(F1) } > 1.
% restaurant.al:126:3: -has_location(Th, R) if has_location(Th, D), door(D), room(R).
-alc_holds_has_location(Th, R, alc_t) :- alc_holds_has_location(Th, D, alc_t), door(D), room(R), alc_t = 0.
-alc_holds_has_location(Th, R, alc_t) :- alc_holds_has_location(Th, D, alc_t), door(D), room(R), alc_holds_has_location(Th, R, alc_t-1), alc_t > 0.
:- alc_holds_has_location(Th, D, alc_t), door(D), room(R), alc_holds_has_location(Th, R, alc_t), alc_t > 0.
% restaurant.al:127:3: -in_hand(R, O2) if in_hand(R, O1), O1 != O2.
:- robot(R), #count { O1 : alc_holds_in_hand(R, O1, alc_t) } > 1.
% restaurant.al:128:3: -in_hand(R, T) if robot(R), table(T).
-alc_holds_in_hand(R, T, alc_t) :- robot(R), table(T), alc_t = 0.
-alc_holds_in_hand(R, T, alc_t) :- robot(R), table(T), alc_holds_in_hand(R, T, alc_t-1), alc_t > 0.
:- robot(R), table(T), alc_holds_in_hand(R, T, alc_t), alc_t > 0.
% restaurant.al:129:3: -in_hand(R, C) if robot(R), chair(C).
-alc_holds_in_hand(R, C, alc_t) :- robot(R), chair(C), alc_t = 0.
-alc_holds_in_hand(R, C, alc_t) :- robot(R), chair(C), alc_holds_in_hand(R, C, alc_t-1), alc_t > 0.
:- robot(R), chair(C), alc_holds_in_hand(R, C, alc_t), alc_t > 0.
% restaurant.al:130:3: can_move(R, L2) if has_location(R, L1), connected(L1, L2).
alc_holds_can_move(R, L2, alc_t) :- alc_holds_has_location(R, L1, alc_t), connected(L1, L2), robot(R).
% restaurant.al:159:3: has_color(O, white) if member(O, table).
alc_holds_has_color(O, white, alc_t) :- member(O, table).
% restaurant.al:160:3: has_size(O, medium) if member(O, table).
alc_holds_has_size(O, medium, alc_t) :- member(O, table).
% restaurant.al:161:3: has_wheels(O, 4) if member(O, table), -has_location(O, kitchen).
alc_holds_has_wheels(O, 4, alc_t) :- member(O, table), not alc_holds_has_location(O, kitchen, alc_t).
% restaurant.al:162:3: has_color(O, white) if member(O, chair).
alc_holds_has_color(O, white, alc_t) :- member(O, chair).
% restaurant.al:163:3: has_size(O, medium) if member(O, chair).
alc_holds_has_size(O, medium, alc_t) :- member(O, chair).
% restaurant.al:164:3: has_wheels(O, 0) if member(O, chair).
alc_holds_has_wheels(O, 0, alc_t) :- member(O, chair).
% restaurant.al:165:3: has_color(O, white) if member(O, dish).
alc_holds_has_color(O, white, alc_t) :- member(O, dish).
% restaurant.al:166:3: has_size(O, small) if member(O, dish).
alc_holds_has_size(O, small, alc_t) :- member(O, dish).
% restaurant.al:167:3: has_wheels(O, 0) if member(O, dish).
alc_holds_has_wheels(O, 0, alc_t) :- member(O, dish).

% --- constraints: `false if ...`

% --- causal laws: effects of the actions at t-1
% restaurant.al:109:3: move(R, L) causes has_location(R, L).
alc_holds_has_location(R, L, alc_t) :- alc_occurs_move(R, L, alc_t-1), alc_t > 0.
% restaurant.al:110:3: pickup(R, O) causes in_hand(R, O).
alc_holds_in_hand(R, O, alc_t) :- alc_occurs_pickup(R, O, alc_t-1), alc_t > 0.
% restaurant.al:111:3: putdown(R, O) causes -in_hand(R, O).
-alc_holds_in_hand(R, O, alc_t) :- alc_occurs_putdown(R, O, alc_t-1), alc_t > 0.
% restaurant.al:112:3: open(R, D) causes is_open(D) if -locked(D).
alc_holds_is_open(D, alc_t) :- alc_occurs_open(_, D, alc_t-1), not alc_holds_locked(D, alc_t-1), alc_t > 0.
% restaurant.al:113:3: seat_person(R, P, T) causes has_location(P, L) if has_location(T, L).
alc_holds_has_location(P, L, alc_t) :- alc_occurs_seat_person(_, P, T, alc_t-1), alc_holds_has_location(T, L, alc_t-1), alc_t > 0.
% restaurant.al:114:3: search_person(R, A) causes located(R, P) if has_location(P, A).
alc_holds_located(R, P, alc_t) :- alc_occurs_search_person(R, A, alc_t-1), alc_holds_has_location(P, A, alc_t-1), alc_t > 0, person(P).
% restaurant.al:115:3: ask_unlock(R, D) causes -locked(D).
-alc_holds_locked(D, alc_t) :- alc_occurs_ask_unlock(_, D, alc_t-1), alc_t > 0.
% restaurant.al:116:3: lock(D) causes locked(D).
alc_holds_locked(D, alc_t) :- alc_occurs_lock(D, alc_t-1), alc_t > 0.
% restaurant.al:117:3: lock(D) causes -is_open(D).
-alc_holds_is_open(D, alc_t) :- alc_occurs_lock(D, alc_t-1), alc_t > 0.
% restaurant.al:118:3: move_person(P, A) causes has_location(P, A).
alc_holds_has_location(P, A, alc_t) :- alc_occurs_move_person(P, A, alc_t-1), alc_t > 0.

% --- inertia for basic fluents. Falsity is absence after step 0: a fluent is false
% at t when it does not hold, and -holds(F, t) is a falsity that a law causes.
% restaurant.al:127:3: -in_hand(R, O2) if in_hand(R, O1), O1 != O2.
alc_moved_6(R, alc_t) :- alc_occurs_pickup(R, _, alc_t-1), alc_t > 0.
% restaurant.al:72:9: has_location
alc_holds_has_location(X1, X2, alc_t) :- alc_holds_has_location(X1, X2, alc_t-1); not -alc_holds_has_location(X1, X2, alc_t); alc_t > 0.
% restaurant.al:73:9: in_hand
alc_holds_in_hand(X1, X2, alc_t) :- alc_holds_in_hand(X1, X2, alc_t-1); not -alc_holds_in_hand(X1, X2, alc_t); not alc_moved_6(X1, alc_t); alc_t > 0.
% restaurant.al:74:9: is_open
alc_holds_is_open(X1, alc_t) :- alc_holds_is_open(X1, alc_t-1); not -alc_holds_is_open(X1, alc_t); alc_t > 0.
% restaurant.al:75:9: locked
alc_holds_locked(X1, alc_t) :- alc_holds_locked(X1, alc_t-1); not -alc_holds_locked(X1, alc_t); alc_t > 0.
% restaurant.al:76:9: located
alc_holds_located(X1, X2, alc_t) :- alc_holds_located(X1, X2, alc_t-1); not -alc_holds_located(X1, X2, alc_t); alc_t > 0.

% --- executability conditions
% restaurant.al:133:3: impossible move(R, L) if has_location(R, L).
:- alc_occurs_move(R, L, alc_t-1), alc_holds_has_location(R, L, alc_t-1), alc_t > 0.
% restaurant.al:134:3: impossible move(R, L) if -can_move(R, L).
:- alc_occurs_move(R, L, alc_t-1), not alc_holds_can_move(R, L, alc_t-1), alc_t > 0.
% restaurant.al:135:3: impossible move(R, L) if has_location(R, D), -is_open(D), L != D.
:- alc_occurs_move(R, L, alc_t-1), alc_holds_has_location(R, D, alc_t-1), not alc_holds_is_open(D, alc_t-1), L != D, alc_t > 0, door(D).
% restaurant.al:136:3: impossible pickup(R, O) if has_location(R, L), -has_location(O, L), place(L).
:- alc_occurs_pickup(R, O, alc_t-1), alc_holds_has_location(R, L, alc_t-1), not alc_holds_has_location(O, L, alc_t-1), place(L), alc_t > 0.
% restaurant.al:137:3: impossible pickup(R, O) if in_hand(R, O).
:- alc_occurs_pickup(R, O, alc_t-1), alc_holds_in_hand(R, O, alc_t-1), alc_t > 0.
% restaurant.al:138:3: impossible pickup(R, O) if in_hand(R, O2).
:- alc_occurs_pickup(R, _, alc_t-1), alc_holds_in_hand(R, _, alc_t-1), alc_t > 0.
% restaurant.al:139:3: impossible putdown(R, O) if -in_hand(R, O).
:- alc_occurs_putdown(R, O, alc_t-1), not alc_holds_in_hand(R, O, alc_t-1), alc_t > 0.
% restaurant.al:140:3: impossible open(R, D) if is_open(D).
:- alc_occurs_open(_, D, alc_t-1), alc_holds_is_open(D, alc_t-1), alc_t > 0.
% restaurant.al:141:3: impossible open(R, D) if -has_location(R, D).
:- alc_occurs_open(R, D, alc_t-1), not alc_holds_has_location(R, D, alc_t-1), alc_t > 0.
% restaurant.al:142:3: impossible ask_unlock(R, D) if -locked(D).
:- alc_occurs_ask_unlock(_, D, alc_t-1), not alc_holds_locked(D, alc_t-1), alc_t > 0.
% restaurant.al:143:3: impossible ask_unlock(R, D) if -has_location(R, D).
:- alc_occurs_ask_unlock(R, D, alc_t-1), not alc_holds_has_location(R, D, alc_t-1), alc_t > 0.
% restaurant.al:144:3: impossible search_person(R, A) if -has_location(R, A).
:- alc_occurs_search_person(R, A, alc_t-1), not alc_holds_has_location(R, A, alc_t-1), alc_t > 0.
% restaurant.al:145:3: impossible seat_person(R, P, T) if -located(R, P).
:- alc_occurs_seat_person(R, P, _, alc_t-1), not alc_holds_located(R, P, alc_t-1), alc_t > 0.
% restaurant.al:146:3: impossible seat_person(R, P, T) if has_location(R, L), -has_location(P, L), place(L).
:- alc_occurs_seat_person(R, P, _, alc_t-1), alc_holds_has_location(R, L, alc_t-1), not alc_holds_has_location(P, L, alc_t-1), place(L), alc_t > 0.
% restaurant.al:147:3: impossible seat_person(R, P, T) if has_location(P, L), has_location(T, L), place(L).
:- alc_occurs_seat_person(_, P, T, alc_t-1), alc_holds_has_location(P, L, alc_t-1), alc_holds_has_location(T, L, alc_t-1), place(L), alc_t > 0.
% restaurant.al:148:3: impossible move_person(P, A) if has_location(P, A).
:- alc_occurs_move_person(P, A, alc_t-1), alc_holds_has_location(P, A, alc_t-1), alc_t > 0.

% --- explanations: exogenous actions that occurred with no record of them
% restaurant.al:90:13: lock
expl(lock(X1), alc_t-1) :- alc_occurs_lock(X1, alc_t-1), not hpd(lock(X1), alc_t-1), alc_t > 0.
% restaurant.al:91:13: move_person
expl(move_person(X1, X2), alc_t-1) :- alc_occurs_move_person(X1, X2, alc_t-1), not hpd(move_person(X1, X2), alc_t-1), alc_t > 0.

#program initial(alc_t).
% The initial state, grounded with step(0) only (for t = 0): what is observed holds;
% defaults fill in what is not; awareness gives every other basic fluent a value.
% --- closed world for defined fluents, for the defaults and CR rules on the initial
% state (the laws read a defined fluent's falsity as absence)
% restaurant.al:77:11: can_move
-alc_holds_can_move(X1, X2, alc_t) :- robot(X1), location(X2), not alc_holds_can_move(X1, X2, alc_t), alc_t = 0.
% restaurant.al:78:11: has_color
-alc_holds_has_color(X1, X2, alc_t) :- object(X1), color(X2), not alc_holds_has_color(X1, X2, alc_t), alc_t = 0.
% restaurant.al:79:11: has_size
-alc_holds_has_size(X1, X2, alc_t) :- object(X1), size(X2), not alc_holds_has_size(X1, X2, alc_t), alc_t = 0.
% restaurant.al:80:11: has_wheels
-alc_holds_has_wheels(X1, X2, alc_t) :- object(X1), wheel_count(X2), not alc_holds_has_wheels(X1, X2, alc_t), alc_t = 0.
% --- observations
% restaurant.al:72:9: has_location
alc_holds_has_location(X1, X2, alc_t) :- obs(has_location(X1, X2), true, alc_t), thing(X1), location(X2), alc_t = 0.
-alc_holds_has_location(X1, X2, alc_t) :- obs(has_location(X1, X2), false, alc_t), thing(X1), location(X2), alc_t = 0.
% restaurant.al:73:9: in_hand
alc_holds_in_hand(X1, X2, alc_t) :- obs(in_hand(X1, X2), true, alc_t), robot(X1), object(X2), alc_t = 0.
-alc_holds_in_hand(X1, X2, alc_t) :- obs(in_hand(X1, X2), false, alc_t), robot(X1), object(X2), alc_t = 0.
% restaurant.al:74:9: is_open
alc_holds_is_open(X1, alc_t) :- obs(is_open(X1), true, alc_t), door(X1), alc_t = 0.
-alc_holds_is_open(X1, alc_t) :- obs(is_open(X1), false, alc_t), door(X1), alc_t = 0.
% restaurant.al:75:9: locked
alc_holds_locked(X1, alc_t) :- obs(locked(X1), true, alc_t), door(X1), alc_t = 0.
-alc_holds_locked(X1, alc_t) :- obs(locked(X1), false, alc_t), door(X1), alc_t = 0.
% restaurant.al:76:9: located
alc_holds_located(X1, X2, alc_t) :- obs(located(X1, X2), true, alc_t), robot(X1), person(X2), alc_t = 0.
-alc_holds_located(X1, X2, alc_t) :- obs(located(X1, X2), false, alc_t), robot(X1), person(X2), alc_t = 0.
% --- defaults and consistency-restoring rules on the initial state
% restaurant.al:174:3: dish_at_table: initially has_location(D, a2) if dish(D).
alc_body(dish_at_table(D)) :- dish(D), alc_t = 0.
alc_holds_has_location(D, a2, alc_t) :- alc_body(dish_at_table(D)), not alc_ab(dish_at_table(D)), not alc_appl(dish_at_table(D)), alc_t = 0.
alc_defaulted(has_location(D, a2)) :- alc_body(dish_at_table(D)), not alc_ab(dish_at_table(D)), alc_t = 0.
{ alc_appl(dish_at_table(D)) } :- alc_body(dish_at_table(D)), not alc_ab(dish_at_table(D)), alc_t = 0.
-alc_holds_has_location(D, a2, alc_t) :- alc_appl(dish_at_table(D)), alc_t = 0.
% restaurant.al:175:3: dish_in_kitchen: initially has_location(D, kitchen) if dish(D).
alc_body(dish_in_kitchen(D)) :- dish(D), alc_t = 0.
alc_holds_has_location(D, kitchen, alc_t) :- alc_body(dish_in_kitchen(D)), not alc_ab(dish_in_kitchen(D)), not alc_appl(dish_in_kitchen(D)), alc_t = 0.
alc_defaulted(has_location(D, kitchen)) :- alc_body(dish_in_kitchen(D)), not alc_ab(dish_in_kitchen(D)), alc_t = 0.
{ alc_appl(dish_in_kitchen(D)) } :- alc_body(dish_in_kitchen(D)), not alc_ab(dish_in_kitchen(D)), alc_t = 0.
-alc_holds_has_location(D, kitchen, alc_t) :- alc_appl(dish_in_kitchen(D)), alc_t = 0.
% restaurant.al:176:3: prefer dish_at_table over dish_in_kitchen.
alc_ab(dish_in_kitchen(D)) :- alc_body(dish_in_kitchen(D)), alc_body(dish_at_table(D)), not alc_ab(dish_at_table(D)), not alc_appl(dish_at_table(D)), alc_t = 0.

% --- awareness
alc_observed(F, alc_t) :- obs(F, V, alc_t), alc_t = 0.
% what a uniqueness law makes false at step 0: the other values of an observed one
% (known, so that awareness leaves them alone) and, for a keyed law, of the one that holds
% what is known at step 0: observed, or following from what is
alc_known(F, alc_t) :- obs(F, true, alc_t), alc_t = 0.
% restaurant.al:121:3: has_location(O, L) if has_location(R, L), in_hand(R, O).
alc_known(has_location(O, L), alc_t) :- alc_known(has_location(R, L), alc_t), alc_known(in_hand(R, O), alc_t), alc_t = 0.
% restaurant.al:122:3: has_location(Th, L2) if has_location(Th, L1), belongs(L1, L2).
alc_known(has_location(Th, L2), alc_t) :- alc_known(has_location(Th, L1), alc_t), belongs(L1, L2), alc_t = 0.
% restaurant.al:130:3: can_move(R, L2) if has_location(R, L1), connected(L1, L2).
alc_known(can_move(R, L2), alc_t) :- alc_known(has_location(R, L1), alc_t), connected(L1, L2), alc_t = 0, robot(R).
% restaurant.al:123:3: -has_location(Th, L2) if has_location(Th, L1), place(L1), place(L2), L1 != L2.
alc_settled_2(Th, alc_t) :- alc_known(has_location(Th, L1), alc_t), place(L1), alc_t = 0.
% restaurant.al:124:3: -has_location(Th, R2) if has_location(Th, R1), room(R1), room(R2), R1 != R2.
alc_settled_3(Th, alc_t) :- alc_known(has_location(Th, R1), alc_t), room(R1), alc_t = 0.
% restaurant.al:125:3: -has_location(Th, F2) if has_location(Th, F1), floor(F1), floor(F2), F1 != F2.
alc_settled_4(Th, alc_t) :- alc_known(has_location(Th, F1), alc_t), floor(F1), alc_t = 0.
% restaurant.al:127:3: -in_hand(R, O2) if in_hand(R, O1), O1 != O2.
alc_settled_6(R, alc_t) :- alc_known(in_hand(R, O1), alc_t), object(O1), alc_t = 0.
alc_unique_6(R, alc_t) :- alc_holds_in_hand(R, O1, alc_t), alc_t = 0.
-alc_holds_in_hand(R, O2, alc_t) :- alc_unique_6(R, alc_t), object(O2), not alc_settled_6(R, alc_t), not alc_holds_in_hand(R, O2, alc_t), alc_t = 0.
% restaurant.al:72:9: has_location
alc_unsettled_2(X1, alc_t) :- thing(X1), not alc_settled_2(X1, alc_t), alc_t = 0.
alc_unsettled_3(X1, alc_t) :- thing(X1), not alc_settled_3(X1, alc_t), alc_t = 0.
alc_unsettled_4(X1, alc_t) :- thing(X1), not alc_settled_4(X1, alc_t), alc_t = 0.
alc_aware_has_location_1(X1, X2, alc_t) :- alc_unsettled_2(X1, alc_t), location(X2), place(X2), alc_t = 0.
alc_holds_has_location(X1, X2, alc_t) | -alc_holds_has_location(X1, X2, alc_t) :- alc_aware_has_location_1(X1, X2, alc_t), not alc_defaulted(has_location(X1, X2)), not alc_observed(has_location(X1, X2), alc_t), alc_t = 0.
alc_aware_has_location_2(X1, X2, alc_t) :- alc_unsettled_3(X1, alc_t), location(X2), room(X2), alc_t = 0.
alc_holds_has_location(X1, X2, alc_t) | -alc_holds_has_location(X1, X2, alc_t) :- alc_aware_has_location_2(X1, X2, alc_t), not alc_defaulted(has_location(X1, X2)), not alc_observed(has_location(X1, X2), alc_t), alc_t = 0.
alc_aware_has_location_3(X1, X2, alc_t) :- alc_unsettled_4(X1, alc_t), location(X2), floor(X2), alc_t = 0.
alc_holds_has_location(X1, X2, alc_t) | -alc_holds_has_location(X1, X2, alc_t) :- alc_aware_has_location_3(X1, X2, alc_t), not alc_defaulted(has_location(X1, X2)), not alc_observed(has_location(X1, X2), alc_t), alc_t = 0.
alc_aware_has_location_4(X1, X2, alc_t) :- thing(X1), location(X2), not place(X2), not room(X2), not floor(X2), alc_t = 0.
alc_holds_has_location(X1, X2, alc_t) | -alc_holds_has_location(X1, X2, alc_t) :- alc_aware_has_location_4(X1, X2, alc_t), not alc_defaulted(has_location(X1, X2)), not alc_observed(has_location(X1, X2), alc_t), alc_t = 0.
% restaurant.al:73:9: in_hand
alc_unsettled_6(X1, alc_t) :- robot(X1), not alc_settled_6(X1, alc_t), alc_t = 0.
alc_aware_in_hand_1(X1, X2, alc_t) :- alc_unsettled_6(X1, alc_t), object(X2), alc_t = 0.
alc_holds_in_hand(X1, X2, alc_t) | -alc_holds_in_hand(X1, X2, alc_t) :- alc_aware_in_hand_1(X1, X2, alc_t), not alc_defaulted(in_hand(X1, X2)), not alc_observed(in_hand(X1, X2), alc_t), alc_t = 0.
% restaurant.al:74:9: is_open
alc_holds_is_open(X1, alc_t) | -alc_holds_is_open(X1, alc_t) :- door(X1), not alc_defaulted(is_open(X1)), not alc_observed(is_open(X1), alc_t), alc_t = 0.
% restaurant.al:75:9: locked
alc_holds_locked(X1, alc_t) | -alc_holds_locked(X1, alc_t) :- door(X1), not alc_defaulted(locked(X1)), not alc_observed(locked(X1), alc_t), alc_t = 0.
% restaurant.al:76:9: located
alc_holds_located(X1, X2, alc_t) | -alc_holds_located(X1, X2, alc_t) :- robot(X1), person(X2), not alc_defaulted(located(X1, X2)), not alc_observed(located(X1, X2), alc_t), alc_t = 0.

#program history(alc_t).
% The history at step t: what happened at t-1 occurred; observations are reality
% checks. Grounded for every step that has records; a planner may leave it out
% after the current step, where there are none.
% restaurant.al:72:9: has_location
:- obs(has_location(X1, X2), true, alc_t), not alc_holds_has_location(X1, X2, alc_t).
:- obs(has_location(X1, X2), false, alc_t), alc_holds_has_location(X1, X2, alc_t).
% restaurant.al:73:9: in_hand
:- obs(in_hand(X1, X2), true, alc_t), not alc_holds_in_hand(X1, X2, alc_t).
:- obs(in_hand(X1, X2), false, alc_t), alc_holds_in_hand(X1, X2, alc_t).
% restaurant.al:74:9: is_open
:- obs(is_open(X1), true, alc_t), not alc_holds_is_open(X1, alc_t).
:- obs(is_open(X1), false, alc_t), alc_holds_is_open(X1, alc_t).
% restaurant.al:75:9: locked
:- obs(locked(X1), true, alc_t), not alc_holds_locked(X1, alc_t).
:- obs(locked(X1), false, alc_t), alc_holds_locked(X1, alc_t).
% restaurant.al:76:9: located
:- obs(located(X1, X2), true, alc_t), not alc_holds_located(X1, X2, alc_t).
:- obs(located(X1, X2), false, alc_t), alc_holds_located(X1, X2, alc_t).
% restaurant.al:77:11: can_move
:- obs(can_move(X1, X2), true, alc_t), not alc_holds_can_move(X1, X2, alc_t).
:- obs(can_move(X1, X2), false, alc_t), alc_holds_can_move(X1, X2, alc_t).
% restaurant.al:78:11: has_color
:- obs(has_color(X1, X2), true, alc_t), not alc_holds_has_color(X1, X2, alc_t).
:- obs(has_color(X1, X2), false, alc_t), alc_holds_has_color(X1, X2, alc_t).
% restaurant.al:79:11: has_size
:- obs(has_size(X1, X2), true, alc_t), not alc_holds_has_size(X1, X2, alc_t).
:- obs(has_size(X1, X2), false, alc_t), alc_holds_has_size(X1, X2, alc_t).
% restaurant.al:80:11: has_wheels
:- obs(has_wheels(X1, X2), true, alc_t), not alc_holds_has_wheels(X1, X2, alc_t).
:- obs(has_wheels(X1, X2), false, alc_t), alc_holds_has_wheels(X1, X2, alc_t).

% restaurant.al:83:9: move
alc_occurs_move(X1, X2, alc_t-1) :- hpd(move(X1, X2), alc_t-1), alc_t > 0.
% restaurant.al:84:9: pickup
alc_occurs_pickup(X1, X2, alc_t-1) :- hpd(pickup(X1, X2), alc_t-1), alc_t > 0.
% restaurant.al:85:9: putdown
alc_occurs_putdown(X1, X2, alc_t-1) :- hpd(putdown(X1, X2), alc_t-1), alc_t > 0.
% restaurant.al:86:9: open
alc_occurs_open(X1, X2, alc_t-1) :- hpd(open(X1, X2), alc_t-1), alc_t > 0.
% restaurant.al:87:9: seat_person
alc_occurs_seat_person(X1, X2, X3, alc_t-1) :- hpd(seat_person(X1, X2, X3), alc_t-1), alc_t > 0.
% restaurant.al:88:9: search_person
alc_occurs_search_person(X1, X2, alc_t-1) :- hpd(search_person(X1, X2), alc_t-1), alc_t > 0.
% restaurant.al:89:9: ask_unlock
alc_occurs_ask_unlock(X1, X2, alc_t-1) :- hpd(ask_unlock(X1, X2), alc_t-1), alc_t > 0.
% restaurant.al:90:13: lock
alc_occurs_lock(X1, alc_t-1) :- hpd(lock(X1), alc_t-1), alc_t > 0.
% restaurant.al:91:13: move_person
alc_occurs_move_person(X1, X2, alc_t-1) :- hpd(move_person(X1, X2), alc_t-1), alc_t > 0.

#program sequential(alc_t).
% planning: agent actions from the current step on, until the goal holds, one at
% each step (an idle step leaves the state as it is, so a shortest plan has none);
% none while the external alc_settling is true, so that a planner can settle the
% history with later steps already ground
#external alc_settling.
1 { alc_occurs_move(X1, X2, alc_t-1) : robot(X1), location(X2), alc_holds_can_move(X1, X2, alc_t-1);
  alc_occurs_pickup(X1, X2, alc_t-1) : robot(X1), object(X2);
  alc_occurs_putdown(X1, X2, alc_t-1) : robot(X1), object(X2), alc_holds_in_hand(X1, X2, alc_t-1);
  alc_occurs_open(X1, X2, alc_t-1) : robot(X1), door(X2), alc_holds_has_location(X1, X2, alc_t-1);
  alc_occurs_seat_person(X1, X2, X3, alc_t-1) : robot(X1), person(X2), table(X3), alc_holds_located(X1, X2, alc_t-1);
  alc_occurs_search_person(X1, X2, alc_t-1) : robot(X1), area(X2), alc_holds_has_location(X1, X2, alc_t-1);
  alc_occurs_ask_unlock(X1, X2, alc_t-1) : robot(X1), door(X2), alc_holds_locked(X2, alc_t-1), alc_holds_has_location(X1, X2, alc_t-1) } 1 :- alc_now(N), alc_t-1 >= N, not goal(alc_t-1), not alc_settling.

#program concurrent(alc_t).
% planning: agent actions from the current step on, until the goal holds, any
% nonempty set of them at each step (none while alc_settling is true)
#external alc_settling.
1 { alc_occurs_move(X1, X2, alc_t-1) : robot(X1), location(X2), alc_holds_can_move(X1, X2, alc_t-1);
  alc_occurs_pickup(X1, X2, alc_t-1) : robot(X1), object(X2);
  alc_occurs_putdown(X1, X2, alc_t-1) : robot(X1), object(X2), alc_holds_in_hand(X1, X2, alc_t-1);
  alc_occurs_open(X1, X2, alc_t-1) : robot(X1), door(X2), alc_holds_has_location(X1, X2, alc_t-1);
  alc_occurs_seat_person(X1, X2, X3, alc_t-1) : robot(X1), person(X2), table(X3), alc_holds_located(X1, X2, alc_t-1);
  alc_occurs_search_person(X1, X2, alc_t-1) : robot(X1), area(X2), alc_holds_has_location(X1, X2, alc_t-1);
  alc_occurs_ask_unlock(X1, X2, alc_t-1) : robot(X1), door(X2), alc_holds_locked(X2, alc_t-1), alc_holds_has_location(X1, X2, alc_t-1) } :- alc_now(N), alc_t-1 >= N, not goal(alc_t-1), not alc_settling.

#program diagnose(alc_t).
% minimal explanations: a CR rule per exogenous action and step before the current one
% (none while the external alc_as_recorded is true: a solver may try the history
% as recorded first, and explain it in the same session only if it must)
#external alc_as_recorded.
% restaurant.al:90:13: lock
{ alc_appl(alc_exogenous(lock(X1), alc_t-1)) } :- door(X1), alc_now(N), alc_t-1 < N, alc_t > 0, not alc_as_recorded.
alc_occurs_lock(X1, alc_t-1) :- alc_appl(alc_exogenous(lock(X1), alc_t-1)).
% restaurant.al:91:13: move_person
{ alc_appl(alc_exogenous(move_person(X1, X2), alc_t-1)) } :- person(X1), area(X2), alc_now(N), alc_t-1 < N, alc_t > 0, not alc_as_recorded.
alc_occurs_move_person(X1, X2, alc_t-1) :- alc_appl(alc_exogenous(move_person(X1, X2), alc_t-1)).

#program diagnose_all(alc_t).
% every explanation: any exogenous actions before the current step (none while
% alc_as_recorded is true)
#external alc_as_recorded.
{ alc_occurs_lock(X1, alc_t-1) : door(X1);
  alc_occurs_move_person(X1, X2, alc_t-1) : person(X1), area(X2) } :- alc_now(N), alc_t-1 < N, alc_t > 0, not alc_as_recorded.

#program cardinality(alc_t).
% CR rules: the fewest applications restore consistency (the paper's choice)
#minimize { 1@1, alc_exogenous(A, alc_t-1) : alc_appl(alc_exogenous(A, alc_t-1)) }.
% restaurant.al:174:3: dish_at_table: initially has_location(D, a2) if dish(D).
#minimize { 1@1, dish_at_table(D) : alc_appl(dish_at_table(D)), alc_t = 0 }.
% restaurant.al:175:3: dish_in_kitchen: initially has_location(D, kitchen) if dish(D).
#minimize { 1@1, dish_in_kitchen(D) : alc_appl(dish_in_kitchen(D)), alc_t = 0 }.
% restaurant.al:169:3: classify: is_a(O, C) :+ object(O).
#minimize { 1@1, classify(O, C) : alc_appl(classify(O, C)), alc_t = 0 }.

#program subset(alc_t).
% CR rules: subset-minimal applications, as in CR-Prolog
% restaurant.al:90:13: lock
#heuristic alc_appl(alc_exogenous(lock(X1), alc_t-1)) : door(X1), alc_t > 0. [1, false]
% restaurant.al:91:13: move_person
#heuristic alc_appl(alc_exogenous(move_person(X1, X2), alc_t-1)) : person(X1), area(X2), alc_t > 0. [1, false]
% restaurant.al:174:3: dish_at_table: initially has_location(D, a2) if dish(D).
#heuristic alc_appl(dish_at_table(D)) : dish(D), alc_t = 0. [1, false]
% restaurant.al:175:3: dish_in_kitchen: initially has_location(D, kitchen) if dish(D).
#heuristic alc_appl(dish_in_kitchen(D)) : dish(D), alc_t = 0. [1, false]
% restaurant.al:169:3: classify: is_a(O, C) :+ object(O).
#heuristic alc_appl(classify(O, C)) : class(C), object(O), alc_t = 0. [1, false]

#program check(alc_t).
#external query(alc_t).
success(alc_t) :- goal(alc_t).
:- query(alc_t), not success(alc_t).

#program interface(alc_t).
% holds/2 and -holds/2 from each fluent's predicate, occurs/2 and -occurs/2 (the
% closed world for actions) from each action's, for the readers of an answer set
% (query, the runtime); the planner, explain and lint do not ground this part.
% restaurant.al:72:9: has_location
holds(has_location(X1, X2), alc_t) :- alc_holds_has_location(X1, X2, alc_t).
-holds(has_location(X1, X2), alc_t) :- -alc_holds_has_location(X1, X2, alc_t).
% restaurant.al:73:9: in_hand
holds(in_hand(X1, X2), alc_t) :- alc_holds_in_hand(X1, X2, alc_t).
-holds(in_hand(X1, X2), alc_t) :- -alc_holds_in_hand(X1, X2, alc_t).
% restaurant.al:74:9: is_open
holds(is_open(X1), alc_t) :- alc_holds_is_open(X1, alc_t).
-holds(is_open(X1), alc_t) :- -alc_holds_is_open(X1, alc_t).
% restaurant.al:75:9: locked
holds(locked(X1), alc_t) :- alc_holds_locked(X1, alc_t).
-holds(locked(X1), alc_t) :- -alc_holds_locked(X1, alc_t).
% restaurant.al:76:9: located
holds(located(X1, X2), alc_t) :- alc_holds_located(X1, X2, alc_t).
-holds(located(X1, X2), alc_t) :- -alc_holds_located(X1, X2, alc_t).
% restaurant.al:77:11: can_move
holds(can_move(X1, X2), alc_t) :- alc_holds_can_move(X1, X2, alc_t).
-holds(can_move(X1, X2), alc_t) :- robot(X1), location(X2), not alc_holds_can_move(X1, X2, alc_t).
% restaurant.al:78:11: has_color
holds(has_color(X1, X2), alc_t) :- alc_holds_has_color(X1, X2, alc_t).
-holds(has_color(X1, X2), alc_t) :- object(X1), color(X2), not alc_holds_has_color(X1, X2, alc_t).
% restaurant.al:79:11: has_size
holds(has_size(X1, X2), alc_t) :- alc_holds_has_size(X1, X2, alc_t).
-holds(has_size(X1, X2), alc_t) :- object(X1), size(X2), not alc_holds_has_size(X1, X2, alc_t).
% restaurant.al:80:11: has_wheels
holds(has_wheels(X1, X2), alc_t) :- alc_holds_has_wheels(X1, X2, alc_t).
-holds(has_wheels(X1, X2), alc_t) :- object(X1), wheel_count(X2), not alc_holds_has_wheels(X1, X2, alc_t).

% restaurant.al:83:9: move
occurs(move(X1, X2), alc_t-1) :- alc_occurs_move(X1, X2, alc_t-1), alc_t > 0.
-occurs(move(X1, X2), alc_t-1) :- robot(X1), location(X2), not alc_occurs_move(X1, X2, alc_t-1), alc_t > 0.
% restaurant.al:84:9: pickup
occurs(pickup(X1, X2), alc_t-1) :- alc_occurs_pickup(X1, X2, alc_t-1), alc_t > 0.
-occurs(pickup(X1, X2), alc_t-1) :- robot(X1), object(X2), not alc_occurs_pickup(X1, X2, alc_t-1), alc_t > 0.
% restaurant.al:85:9: putdown
occurs(putdown(X1, X2), alc_t-1) :- alc_occurs_putdown(X1, X2, alc_t-1), alc_t > 0.
-occurs(putdown(X1, X2), alc_t-1) :- robot(X1), object(X2), not alc_occurs_putdown(X1, X2, alc_t-1), alc_t > 0.
% restaurant.al:86:9: open
occurs(open(X1, X2), alc_t-1) :- alc_occurs_open(X1, X2, alc_t-1), alc_t > 0.
-occurs(open(X1, X2), alc_t-1) :- robot(X1), door(X2), not alc_occurs_open(X1, X2, alc_t-1), alc_t > 0.
% restaurant.al:87:9: seat_person
occurs(seat_person(X1, X2, X3), alc_t-1) :- alc_occurs_seat_person(X1, X2, X3, alc_t-1), alc_t > 0.
-occurs(seat_person(X1, X2, X3), alc_t-1) :- robot(X1), person(X2), table(X3), not alc_occurs_seat_person(X1, X2, X3, alc_t-1), alc_t > 0.
% restaurant.al:88:9: search_person
occurs(search_person(X1, X2), alc_t-1) :- alc_occurs_search_person(X1, X2, alc_t-1), alc_t > 0.
-occurs(search_person(X1, X2), alc_t-1) :- robot(X1), area(X2), not alc_occurs_search_person(X1, X2, alc_t-1), alc_t > 0.
% restaurant.al:89:9: ask_unlock
occurs(ask_unlock(X1, X2), alc_t-1) :- alc_occurs_ask_unlock(X1, X2, alc_t-1), alc_t > 0.
-occurs(ask_unlock(X1, X2), alc_t-1) :- robot(X1), door(X2), not alc_occurs_ask_unlock(X1, X2, alc_t-1), alc_t > 0.
% restaurant.al:90:13: lock
occurs(lock(X1), alc_t-1) :- alc_occurs_lock(X1, alc_t-1), alc_t > 0.
-occurs(lock(X1), alc_t-1) :- door(X1), not alc_occurs_lock(X1, alc_t-1), alc_t > 0.
% restaurant.al:91:13: move_person
occurs(move_person(X1, X2), alc_t-1) :- alc_occurs_move_person(X1, X2, alc_t-1), alc_t > 0.
-occurs(move_person(X1, X2), alc_t-1) :- person(X1), area(X2), not alc_occurs_move_person(X1, X2, alc_t-1), alc_t > 0.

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
% restaurant.al:133:3: impossible move(R, L) if has_location(R, L).
alc_condition(has_location(R, L), alc_t-1) :- occurs(move(R, L), alc_t-1), holds(has_location(R, L), alc_t-1), location(L), robot(R), alc_t > 0.
% restaurant.al:134:3: impossible move(R, L) if -can_move(R, L).
alc_condition(can_move(R, L), alc_t-1) :- occurs(move(R, L), alc_t-1), not holds(can_move(R, L), alc_t-1), location(L), robot(R), alc_t > 0.
% restaurant.al:135:3: impossible move(R, L) if has_location(R, D), -is_open(D), L != D.
alc_condition(has_location(R, D), alc_t-1) :- occurs(move(R, L), alc_t-1), holds(has_location(R, D), alc_t-1), L != D, door(D), location(L), robot(R), alc_t > 0.
alc_condition(is_open(D), alc_t-1) :- occurs(move(R, L), alc_t-1), not holds(is_open(D), alc_t-1), holds(has_location(R, D), alc_t-1), L != D, door(D), location(L), robot(R), alc_t > 0.
% restaurant.al:136:3: impossible pickup(R, O) if has_location(R, L), -has_location(O, L), place(L).
alc_condition(has_location(R, L), alc_t-1) :- occurs(pickup(R, O), alc_t-1), holds(has_location(R, L), alc_t-1), place(L), place(L), object(O), robot(R), alc_t > 0.
alc_condition(has_location(O, L), alc_t-1) :- occurs(pickup(R, O), alc_t-1), not holds(has_location(O, L), alc_t-1), holds(has_location(R, L), alc_t-1), place(L), place(L), object(O), robot(R), alc_t > 0.
% restaurant.al:137:3: impossible pickup(R, O) if in_hand(R, O).
alc_condition(in_hand(R, O), alc_t-1) :- occurs(pickup(R, O), alc_t-1), holds(in_hand(R, O), alc_t-1), object(O), robot(R), alc_t > 0.
% restaurant.al:138:3: impossible pickup(R, O) if in_hand(R, O2).
alc_condition(in_hand(R, O2), alc_t-1) :- occurs(pickup(R, O), alc_t-1), holds(in_hand(R, O2), alc_t-1), object(O), object(O2), robot(R), alc_t > 0.
% restaurant.al:139:3: impossible putdown(R, O) if -in_hand(R, O).
alc_condition(in_hand(R, O), alc_t-1) :- occurs(putdown(R, O), alc_t-1), not holds(in_hand(R, O), alc_t-1), object(O), robot(R), alc_t > 0.
% restaurant.al:140:3: impossible open(R, D) if is_open(D).
alc_condition(is_open(D), alc_t-1) :- occurs(open(R, D), alc_t-1), holds(is_open(D), alc_t-1), door(D), robot(R), alc_t > 0.
% restaurant.al:141:3: impossible open(R, D) if -has_location(R, D).
alc_condition(has_location(R, D), alc_t-1) :- occurs(open(R, D), alc_t-1), not holds(has_location(R, D), alc_t-1), door(D), robot(R), alc_t > 0.
% restaurant.al:142:3: impossible ask_unlock(R, D) if -locked(D).
alc_condition(locked(D), alc_t-1) :- occurs(ask_unlock(R, D), alc_t-1), not holds(locked(D), alc_t-1), door(D), robot(R), alc_t > 0.
% restaurant.al:143:3: impossible ask_unlock(R, D) if -has_location(R, D).
alc_condition(has_location(R, D), alc_t-1) :- occurs(ask_unlock(R, D), alc_t-1), not holds(has_location(R, D), alc_t-1), door(D), robot(R), alc_t > 0.
% restaurant.al:144:3: impossible search_person(R, A) if -has_location(R, A).
alc_condition(has_location(R, A), alc_t-1) :- occurs(search_person(R, A), alc_t-1), not holds(has_location(R, A), alc_t-1), area(A), robot(R), alc_t > 0.
% restaurant.al:145:3: impossible seat_person(R, P, T) if -located(R, P).
alc_condition(located(R, P), alc_t-1) :- occurs(seat_person(R, P, T), alc_t-1), not holds(located(R, P), alc_t-1), person(P), robot(R), table(T), alc_t > 0.
% restaurant.al:146:3: impossible seat_person(R, P, T) if has_location(R, L), -has_location(P, L), place(L).
alc_condition(has_location(R, L), alc_t-1) :- occurs(seat_person(R, P, T), alc_t-1), holds(has_location(R, L), alc_t-1), place(L), place(L), person(P), robot(R), table(T), alc_t > 0.
alc_condition(has_location(P, L), alc_t-1) :- occurs(seat_person(R, P, T), alc_t-1), not holds(has_location(P, L), alc_t-1), holds(has_location(R, L), alc_t-1), place(L), place(L), person(P), robot(R), table(T), alc_t > 0.
% restaurant.al:147:3: impossible seat_person(R, P, T) if has_location(P, L), has_location(T, L), place(L).
alc_condition(has_location(P, L), alc_t-1) :- occurs(seat_person(R, P, T), alc_t-1), holds(has_location(P, L), alc_t-1), place(L), place(L), person(P), robot(R), table(T), alc_t > 0.
alc_condition(has_location(T, L), alc_t-1) :- occurs(seat_person(R, P, T), alc_t-1), holds(has_location(T, L), alc_t-1), place(L), place(L), person(P), robot(R), table(T), alc_t > 0.
% restaurant.al:148:3: impossible move_person(P, A) if has_location(P, A).
alc_condition(has_location(P, A), alc_t-1) :- occurs(move_person(P, A), alc_t-1), holds(has_location(P, A), alc_t-1), area(A), person(P), alc_t > 0.

alc_mentioned(F, alc_t-1) :- alc_condition(F, alc_t-1).

% --- (1) the constants of the actions
% the constants of ask_unlock
alc_relevant_object(X1, alc_t-1) :- occurs(ask_unlock(X1, X2), alc_t-1), alc_t > 0.
alc_relevant_object(X2, alc_t-1) :- occurs(ask_unlock(X1, X2), alc_t-1), alc_t > 0.
% the constants of lock
alc_relevant_object(X1, alc_t-1) :- occurs(lock(X1), alc_t-1), alc_t > 0.
% the constants of move
alc_relevant_object(X1, alc_t-1) :- occurs(move(X1, X2), alc_t-1), alc_t > 0.
alc_relevant_object(X2, alc_t-1) :- occurs(move(X1, X2), alc_t-1), alc_t > 0.
% the constants of move_person
alc_relevant_object(X1, alc_t-1) :- occurs(move_person(X1, X2), alc_t-1), alc_t > 0.
alc_relevant_object(X2, alc_t-1) :- occurs(move_person(X1, X2), alc_t-1), alc_t > 0.
% the constants of open
alc_relevant_object(X1, alc_t-1) :- occurs(open(X1, X2), alc_t-1), alc_t > 0.
alc_relevant_object(X2, alc_t-1) :- occurs(open(X1, X2), alc_t-1), alc_t > 0.
% the constants of pickup
alc_relevant_object(X1, alc_t-1) :- occurs(pickup(X1, X2), alc_t-1), alc_t > 0.
alc_relevant_object(X2, alc_t-1) :- occurs(pickup(X1, X2), alc_t-1), alc_t > 0.
% the constants of putdown
alc_relevant_object(X1, alc_t-1) :- occurs(putdown(X1, X2), alc_t-1), alc_t > 0.
alc_relevant_object(X2, alc_t-1) :- occurs(putdown(X1, X2), alc_t-1), alc_t > 0.
% the constants of search_person
alc_relevant_object(X1, alc_t-1) :- occurs(search_person(X1, X2), alc_t-1), alc_t > 0.
alc_relevant_object(X2, alc_t-1) :- occurs(search_person(X1, X2), alc_t-1), alc_t > 0.
% the constants of seat_person
alc_relevant_object(X1, alc_t-1) :- occurs(seat_person(X1, X2, X3), alc_t-1), alc_t > 0.
alc_relevant_object(X2, alc_t-1) :- occurs(seat_person(X1, X2, X3), alc_t-1), alc_t > 0.
alc_relevant_object(X3, alc_t-1) :- occurs(seat_person(X1, X2, X3), alc_t-1), alc_t > 0.

% --- the arguments of mentioned fluents are relevant; a fluent is relevant when all its arguments are
% the arguments of can_move
alc_relevant_object(X1, alc_t-1) :- alc_mentioned(can_move(X1, X2), alc_t-1).
alc_relevant_object(X2, alc_t-1) :- alc_mentioned(can_move(X1, X2), alc_t-1).
alc_relevant_fluent(can_move(X1, X2), alc_t-1) :- alc_relevant_object(X1, alc_t-1), alc_relevant_object(X2, alc_t-1), robot(X1), location(X2).
% the arguments of has_color
alc_relevant_object(X1, alc_t-1) :- alc_mentioned(has_color(X1, X2), alc_t-1).
alc_relevant_object(X2, alc_t-1) :- alc_mentioned(has_color(X1, X2), alc_t-1).
alc_relevant_fluent(has_color(X1, X2), alc_t-1) :- alc_relevant_object(X1, alc_t-1), alc_relevant_object(X2, alc_t-1), object(X1), color(X2).
% the arguments of has_location
alc_relevant_object(X1, alc_t-1) :- alc_mentioned(has_location(X1, X2), alc_t-1).
alc_relevant_object(X2, alc_t-1) :- alc_mentioned(has_location(X1, X2), alc_t-1).
alc_relevant_fluent(has_location(X1, X2), alc_t-1) :- alc_relevant_object(X1, alc_t-1), alc_relevant_object(X2, alc_t-1), thing(X1), location(X2).
% the arguments of has_size
alc_relevant_object(X1, alc_t-1) :- alc_mentioned(has_size(X1, X2), alc_t-1).
alc_relevant_object(X2, alc_t-1) :- alc_mentioned(has_size(X1, X2), alc_t-1).
alc_relevant_fluent(has_size(X1, X2), alc_t-1) :- alc_relevant_object(X1, alc_t-1), alc_relevant_object(X2, alc_t-1), object(X1), size(X2).
% the arguments of has_wheels
alc_relevant_object(X1, alc_t-1) :- alc_mentioned(has_wheels(X1, X2), alc_t-1).
alc_relevant_object(X2, alc_t-1) :- alc_mentioned(has_wheels(X1, X2), alc_t-1).
alc_relevant_fluent(has_wheels(X1, X2), alc_t-1) :- alc_relevant_object(X1, alc_t-1), alc_relevant_object(X2, alc_t-1), object(X1), wheel_count(X2).
% the arguments of in_hand
alc_relevant_object(X1, alc_t-1) :- alc_mentioned(in_hand(X1, X2), alc_t-1).
alc_relevant_object(X2, alc_t-1) :- alc_mentioned(in_hand(X1, X2), alc_t-1).
alc_relevant_fluent(in_hand(X1, X2), alc_t-1) :- alc_relevant_object(X1, alc_t-1), alc_relevant_object(X2, alc_t-1), robot(X1), object(X2).
% the arguments of is_open
alc_relevant_object(X1, alc_t-1) :- alc_mentioned(is_open(X1), alc_t-1).
alc_relevant_fluent(is_open(X1), alc_t-1) :- alc_relevant_object(X1, alc_t-1), door(X1).
% the arguments of located
alc_relevant_object(X1, alc_t-1) :- alc_mentioned(located(X1, X2), alc_t-1).
alc_relevant_object(X2, alc_t-1) :- alc_mentioned(located(X1, X2), alc_t-1).
alc_relevant_fluent(located(X1, X2), alc_t-1) :- alc_relevant_object(X1, alc_t-1), alc_relevant_object(X2, alc_t-1), robot(X1), person(X2).
% the arguments of locked
alc_relevant_object(X1, alc_t-1) :- alc_mentioned(locked(X1), alc_t-1).
alc_relevant_fluent(locked(X1), alc_t-1) :- alc_relevant_object(X1, alc_t-1), door(X1).


#program state(alc_t).
% A state given from outside (a runtime's own estimate) as facts holds(F, t) for
% its true basic fluents: the state constraints with a positive head complete
% it, and every fluent not derived true is false. Ground it, not step(t), to ask
% what is relevant between two such states; the planner never grounds it.

step(alc_t).
% restaurant.al:121:3: has_location(O, L) if has_location(R, L), in_hand(R, O).
holds(has_location(O, L), alc_t) :- holds(has_location(R, L), alc_t), holds(in_hand(R, O), alc_t).
% restaurant.al:122:3: has_location(Th, L2) if has_location(Th, L1), belongs(L1, L2).
holds(has_location(Th, L2), alc_t) :- holds(has_location(Th, L1), alc_t), belongs(L1, L2).
% restaurant.al:130:3: can_move(R, L2) if has_location(R, L1), connected(L1, L2).
holds(can_move(R, L2), alc_t) :- holds(has_location(R, L1), alc_t), connected(L1, L2), robot(R).
% restaurant.al:159:3: has_color(O, white) if member(O, table).
holds(has_color(O, white), alc_t) :- member(O, table).
% restaurant.al:160:3: has_size(O, medium) if member(O, table).
holds(has_size(O, medium), alc_t) :- member(O, table).
% restaurant.al:161:3: has_wheels(O, 4) if member(O, table), -has_location(O, kitchen).
holds(has_wheels(O, 4), alc_t) :- member(O, table), -holds(has_location(O, kitchen), alc_t).
% restaurant.al:162:3: has_color(O, white) if member(O, chair).
holds(has_color(O, white), alc_t) :- member(O, chair).
% restaurant.al:163:3: has_size(O, medium) if member(O, chair).
holds(has_size(O, medium), alc_t) :- member(O, chair).
% restaurant.al:164:3: has_wheels(O, 0) if member(O, chair).
holds(has_wheels(O, 0), alc_t) :- member(O, chair).
% restaurant.al:165:3: has_color(O, white) if member(O, dish).
holds(has_color(O, white), alc_t) :- member(O, dish).
% restaurant.al:166:3: has_size(O, small) if member(O, dish).
holds(has_size(O, small), alc_t) :- member(O, dish).
% restaurant.al:167:3: has_wheels(O, 0) if member(O, dish).
holds(has_wheels(O, 0), alc_t) :- member(O, dish).

% --- false: the negative literals the constraints above use
% restaurant.al:161:3: has_wheels(O, 4) if member(O, table), -has_location(O, kitchen).
-holds(has_location(O, kitchen), alc_t) :- object(O), not holds(has_location(O, kitchen), alc_t).

