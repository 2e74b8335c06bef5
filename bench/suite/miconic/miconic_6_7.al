% 6 floors, 7 passengers, seed 5 (bench/suite/generate.py).

objects
  f0, f1, f2, f3, f4, f5 : floor.
  p1, p2, p3, p4, p5, p6, p7 : passenger.

laws
  origin(p1, f4).
  destin(p1, f2).
  origin(p2, f5).
  destin(p2, f2).
  origin(p3, f5).
  destin(p3, f4).
  origin(p4, f0).
  destin(p4, f3).
  origin(p5, f1).
  destin(p5, f0).
  origin(p6, f1).
  destin(p6, f0).
  origin(p7, f2).
  destin(p7, f3).

initially
  lift(f0).
  -boarded(p1).
  -served(p1).
  -boarded(p2).
  -served(p2).
  -boarded(p3).
  -served(p3).
  -boarded(p4).
  -served(p4).
  -boarded(p5).
  -served(p5).
  -boarded(p6).
  -served(p6).
  -boarded(p7).
  -served(p7).

goal
  served(p1).
  served(p2).
  served(p3).
  served(p4).
  served(p5).
  served(p6).
  served(p7).
