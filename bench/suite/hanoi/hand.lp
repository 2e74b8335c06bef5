% Towers of Hanoi, as one writes it for clingo. Facts: disc/1, peg/1, fits/2
% (the smaller disc on the larger), init(F), goal(F) (F as in hanoi.al).

#program base.
place(X) :- disc(X).
place(X) :- peg(X).
fits(D, P) :- disc(D), peg(P).
on(D, P, 0) :- init(on(D, P)).

#program step(t).
1 { occurs(move(D, P), t) : fits(D, P) } 1 :- t > 0.

on(D, P, t) :- occurs(move(D, P), t).
on(D, P, t) :- on(D, P, t-1), not moved(D, t), t > 0.
moved(D, t) :- occurs(move(D, _), t).
covered(P, t) :- on(_, P, t).

:- occurs(move(D, _), t), covered(D, t-1).
:- occurs(move(_, P), t), covered(P, t-1).
:- occurs(move(D, P), t), on(D, P, t-1).

% at most one disc on a place: redundant, but it prunes the search (hanoi_4_7
% 4.0 s without, 1.0 s with; the same count for the place of a disc does not pay)
:- place(P), #count { D : on(D, P, t) } > 1.

#program check(t).
#external query(t).
:- query(t), goal(on(D, P)), not on(D, P, t).
