% Sokoban, as one writes it for clingo. Facts: cell/1, adj/2, inline/3,
% init(F), goal(F) (F as in sokoban.al).

#program base.
player(C, 0) :- init(player(C)).
box(C, 0) :- init(box(C)).

#program step(t).
1 { occurs(walk(C), t) : cell(C);
    occurs(push(C, D), t) : inline(_, C, D) } 1 :- t > 0.

player(C, t) :- occurs(walk(C), t).
player(C, t) :- occurs(push(C, _), t).
player(C, t) :- player(C, t-1), t > 0, not stepped(t).
stepped(t) :- occurs(walk(_), t).
stepped(t) :- occurs(push(_, _), t).
box(D, t) :- occurs(push(_, D), t).
box(C, t) :- box(C, t-1), t > 0, not occurs(push(C, _), t).

:- occurs(walk(C), t), not reach(C, t-1).
reach(C, t) :- player(P, t), adj(P, C).
:- occurs(walk(C), t), box(C, t-1).
:- occurs(push(C, D), t), not can_push(C, D, t-1).
can_push(C, D, t) :- player(P, t), inline(P, C, D).
:- occurs(push(C, _), t), not box(C, t-1).
:- occurs(push(_, D), t), box(D, t-1).

% No count for "at most one position": it is redundant here too, and it does
% not pay (sokoban_a 3.6 s without, 33 s with).

#program check(t).
#external query(t).
:- query(t), goal(box(C)), not box(C, t).
:- query(t), goal(player(C)), not player(C, t).
