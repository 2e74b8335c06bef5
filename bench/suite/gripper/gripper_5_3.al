% 5 balls from rooma, roomb to roomc (bench/suite/generate.py).

objects
  rooma, roomb, roomc : room.
  left, right : gripper.
  b1, b2, b3, b4, b5 : ball.

initially
  robby(rooma).
  loc(b1, rooma).
  loc(b2, roomb).
  loc(b3, rooma).
  loc(b4, roomb).
  loc(b5, rooma).

goal
  loc(b1, roomc).
  loc(b2, roomc).
  loc(b3, roomc).
  loc(b4, roomc).
  loc(b5, roomc).
