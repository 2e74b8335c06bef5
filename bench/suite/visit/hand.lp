% Grid visiting, as one writes it for clingo: only the target cells' visits
% are remembered. Facts: cell/1, adj/2, init(F), goal(F) (F as in visit.al).

#program base.
at(C, 0) :- init(at(C)).
target(C) :- goal(visited(C)).
visited(C, 0) :- init(visited(C)), target(C).

#program step(t).
1 { occurs(move(C), t) : cell(C) } 1 :- t > 0.

at(C, t) :- occurs(move(C), t).
at(C, t) :- at(C, t-1), t > 0, not moved(t).
moved(t) :- occurs(move(_), t).
visited(C, t) :- occurs(move(C), t), target(C).
visited(C, t) :- visited(C, t-1), t > 0.

:- occurs(move(C), t), not near(C, t-1).
near(C, t) :- at(P, t), adj(P, C).

% No count for "at most one position": it is redundant here too, and it does
% not pay (visit_b 3.0 s without, 7.9 s with).

#program check(t).
#external query(t).
:- query(t), target(C), not visited(C, t).
