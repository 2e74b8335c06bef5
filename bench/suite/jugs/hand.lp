% Water jugs, as one writes it for clingo: the amount of each jug by one atom
% per step, pouring by arithmetic. Facts: jug/1, cap/2, init(F), goal(F) (F as
% in jugs.al).

#program base.
water(J, A, 0) :- init(water(J, A)).

#program step(t).
1 { occurs(fill(J), t) : jug(J);
    occurs(empty(J), t) : jug(J);
    occurs(pour(J1, J2), t) : jug(J1), jug(J2), J1 != J2 } 1 :- t > 0.

water(J, C, t) :- occurs(fill(J), t), cap(J, C).
water(J, 0, t) :- occurs(empty(J), t).
water(J2, M, t) :- occurs(pour(J1, J2), t), water(J1, A1, t-1), water(J2, A2, t-1), cap(J2, C),
                   M = #min { A1 + A2; C }.
water(J1, A1 + A2 - M, t) :- occurs(pour(J1, J2), t), water(J1, A1, t-1), water(J2, A2, t-1), cap(J2, C),
                             M = #min { A1 + A2; C }.
changed(J, t) :- occurs(fill(J), t).
changed(J, t) :- occurs(empty(J), t).
changed(J, t) :- occurs(pour(J, _), t).
changed(J, t) :- occurs(pour(_, J), t).
water(J, A, t) :- water(J, A, t-1), t > 0, not changed(J, t).

:- occurs(fill(J), t), water(J, C, t-1), cap(J, C).
:- occurs(empty(J), t), water(J, 0, t-1).
:- occurs(pour(J1, _), t), water(J1, 0, t-1).
:- occurs(pour(_, J2), t), water(J2, C, t-1), cap(J2, C).

% one amount per jug: redundant, but it prunes the search (jugs_13_19_4 3.5 s
% without, 0.7 s with)
:- jug(J), #count { A : water(J, A, t) } > 1.

#program check(t).
#external query(t).
:- query(t), goal(water(J, A)), not water(J, A, t).
