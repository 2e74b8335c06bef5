% Undeclared names, wrong arities and sorts, a lower-case variable, and a typo.
sorts
  robot, place.
  area :: place.
objects
  rob1 : robot.
  a1, a2 : area.
statics
  connected(place, place).
fluents
  basic at(robot, place).
  defined can_go(robot, place).
actions
  agent go(robot, place).
laws
  connected(a1, a2).
  connected(a1, rob1).
  go(r, p) causes at(r, p).
  go(R, P) causes at(R).
  can_go(R, P) if at(R, Q), conected(Q, P).
  -can_go(R, P) if at(R, P).
  impossible go(R, P) if -can_go(R, P), sometimes(R).
