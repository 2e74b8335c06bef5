% The sort hierarchy and variables: a cycle, an undeclared parent, conflicting
% and uninferable variables, a static that depends on a fluent, reserved names.
sorts
  a :: b.
  b :: a.
  c :: nowhere.
  robot.
  place.
  t.
objects
  rob1 : robot.
statics
  fixed(robot).
  alc_mine(robot).
fluents
  basic at(robot, place).
laws
  at(R, R) if fixed(R).
  fixed(R) if at(R, P).
  at(R, P) if fixed(R), X != P.
