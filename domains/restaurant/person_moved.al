% A person not where the robot expects (the paper's second exogenous action,
% Sec. 3): guest p1 was seen at a2, the robot moved there from a1 and does not
% see p1. `alc explain` finds that p1 walked away (move_person) before the robot
% arrived, to one of the other areas.

initially
  has_location(rob1, a1).
  -in_hand(rob1, ds1).                  % the robot's hand is empty
  has_location(ds1, a4).
  -located(rob1, p1).
  -is_open(d2).
  -locked(d2).
  has_location(t1, a1).
  has_location(t2, a4).
  has_location(c1, a2).
  has_location(p1, a2).

history
  hpd(move(rob1, a2), 0).
  obs(has_location(p1, a2), false, 1).
