% Jugs of 13, 19 litres, empty; wanted: 9 in j2 (bench/suite/generate.py).

objects
  j1, j2 : jug.

laws
  cap(j1, 13).
  cap(j2, 19).

initially
  water(j1, 0).
  water(j2, 0).

goal
  water(j2, 9).
