% Gripper, as one writes it for clingo: a predicate per fluent and action,
% frame axioms, one action per step, executability as integrity constraints.
% Facts: room/1, gripper/1, ball/1, init(F), goal(F) (F as in gripper.al).

#program base.
robby(R, 0) :- init(robby(R)).
at(B, R, 0) :- init(loc(B, R)), room(R).
carry(B, G, 0) :- init(loc(B, G)), gripper(G).

#program step(t).
1 { occurs(move(R), t) : room(R);
    occurs(pick(B, G), t) : ball(B), gripper(G);
    occurs(drop(B, G), t) : ball(B), gripper(G) } 1 :- t > 0.

robby(R, t) :- occurs(move(R), t).
robby(R, t) :- robby(R, t-1), not moved(t), t > 0.
moved(t) :- occurs(move(_), t).

carry(B, G, t) :- occurs(pick(B, G), t).
carry(B, G, t) :- carry(B, G, t-1), not occurs(drop(B, G), t), t > 0.

at(B, R, t) :- occurs(drop(B, _), t), robby(R, t-1).
at(B, R, t) :- at(B, R, t-1), not picked(B, t), t > 0.
picked(B, t) :- occurs(pick(B, _), t).

:- occurs(move(R), t), robby(R, t-1).
:- occurs(pick(_, G), t), carry(_, G, t-1).
:- occurs(pick(B, _), t), not reachable(B, t-1).
reachable(B, t) :- at(B, R, t), robby(R, t).
:- occurs(drop(B, G), t), not carry(B, G, t-1).

% at most one place per ball and robot, one ball per gripper: redundant given
% the frame axioms, but they prune the search (gripper_6 7.0 s without, 1.9 s with)
:- #count { R : robby(R, t) } > 1.
:- ball(B), #count { R : at(B, R, t); G : carry(B, G, t) } > 1.
:- gripper(G), #count { B : carry(B, G, t) } > 1.

#program check(t).
#external query(t).
:- query(t), goal(loc(B, R)), room(R), not at(B, R, t).
:- query(t), goal(robby(R)), not robby(R, t).
