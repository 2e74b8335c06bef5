% 6 balls from rooma to roomb (bench/suite/generate.py).

objects
  rooma, roomb : room.
  left, right : gripper.
  b1, b2, b3, b4, b5, b6 : ball.

initially
  robby(rooma).
  loc(b1, rooma).
  loc(b2, rooma).
  loc(b3, rooma).
  loc(b4, rooma).
  loc(b5, rooma).
  loc(b6, rooma).

goal
  loc(b1, roomb).
  loc(b2, roomb).
  loc(b3, roomb).
  loc(b4, roomb).
  loc(b5, roomb).
  loc(b6, roomb).
