%* Water jugs (Die Hard's puzzle, generalised): jugs of given capacities are
   filled from a tap, emptied, or poured one into another until the first is
   empty or the second full. The amounts are integers, and pouring computes the
   new ones. The instances (jugs_*.al, written by bench/suite/generate.py) give
   each jug's capacity, all jugs empty, and the amounts wanted. The
   hand-written encoding is hand.lp beside this file.
*%

sorts
  jug.
  amount = 0..20.

statics
  cap(jug, amount).

fluents
  basic water(jug, amount).

actions
  agent fill(jug).
  agent empty(jug).
  agent pour(jug, jug).

laws
  -water(J, A2) if water(J, A1), A1 != A2.

  fill(J) causes water(J, C) if cap(J, C).
  empty(J) causes water(J, 0).
  pour(J1, J2) causes water(J2, A1 + A2) if water(J1, A1), water(J2, A2), cap(J2, C), A1 + A2 <= C.
  pour(J1, J2) causes water(J1, 0) if water(J1, A1), water(J2, A2), cap(J2, C), A1 + A2 <= C.
  pour(J1, J2) causes water(J2, C) if water(J1, A1), water(J2, A2), cap(J2, C), A1 + A2 > C.
  pour(J1, J2) causes water(J1, A1 + A2 - C) if water(J1, A1), water(J2, A2), cap(J2, C), A1 + A2 > C.

  impossible pour(J, J).
  impossible fill(J) if water(J, C), cap(J, C).
  impossible empty(J) if water(J, 0).
  impossible pour(J1, J2) if water(J1, 0).
  impossible pour(J1, J2) if water(J2, C), cap(J2, C).
