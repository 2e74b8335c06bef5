% Miconic, as one writes it for clingo. Facts: floor/1, passenger/1,
% origin/2, destin/2, init(F), goal(F) (F as in miconic.al).

#program base.
lift(F, 0) :- init(lift(F)).
boarded(P, 0) :- init(boarded(P)).
served(P, 0) :- init(served(P)).

#program step(t).
1 { occurs(go(F), t) : floor(F);
    occurs(board(P), t) : passenger(P);
    occurs(depart(P), t) : passenger(P) } 1 :- t > 0.

lift(F, t) :- occurs(go(F), t).
lift(F, t) :- lift(F, t-1), not went(t), t > 0.
went(t) :- occurs(go(_), t).
boarded(P, t) :- occurs(board(P), t).
boarded(P, t) :- boarded(P, t-1), not occurs(depart(P), t), t > 0.
served(P, t) :- occurs(depart(P), t).
served(P, t) :- served(P, t-1), t > 0.

:- occurs(go(F), t), lift(F, t-1).
:- occurs(board(P), t), boarded(P, t-1).
:- occurs(board(P), t), served(P, t-1).
:- occurs(board(P), t), origin(P, F), not lift(F, t-1).
:- occurs(depart(P), t), not boarded(P, t-1).
:- occurs(depart(P), t), destin(P, F), not lift(F, t-1).

% at most one floor: redundant, but it prunes the search (miconic_6_7 7.2 s
% without, 0.8 s with)
:- #count { F : lift(F, t) } > 1.

#program check(t).
#external query(t).
:- query(t), goal(served(P)), not served(P, t).
:- query(t), goal(lift(F)), not lift(F, t).
