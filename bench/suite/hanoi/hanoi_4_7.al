% 7 discs from peg p1 to peg p4, 4 pegs (bench/suite/generate.py).

objects
  d1, d2, d3, d4, d5, d6, d7 : disc.
  p1, p2, p3, p4 : peg.

laws
  fits(d1, d2).
  fits(d1, d3).
  fits(d1, d4).
  fits(d1, d5).
  fits(d1, d6).
  fits(d1, d7).
  fits(d2, d3).
  fits(d2, d4).
  fits(d2, d5).
  fits(d2, d6).
  fits(d2, d7).
  fits(d3, d4).
  fits(d3, d5).
  fits(d3, d6).
  fits(d3, d7).
  fits(d4, d5).
  fits(d4, d6).
  fits(d4, d7).
  fits(d5, d6).
  fits(d5, d7).
  fits(d6, d7).

initially
  on(d1, d2).
  on(d2, d3).
  on(d3, d4).
  on(d4, d5).
  on(d5, d6).
  on(d6, d7).
  on(d7, p1).

goal
  on(d1, d2).
  on(d2, d3).
  on(d3, d4).
  on(d4, d5).
  on(d5, d6).
  on(d6, d7).
  on(d7, p4).
