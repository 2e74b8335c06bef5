% As fetch_dish.al, but when the robot reaches a2 it does not see ds2 there.
% The default that put ds2 on the table does not hold (its CR rule restores
% consistency), so the weaker default applies: ds2 is still in the kitchen,
% and the plan from step 1 goes through the door to fetch it.

objects
  ds2 : dish.

initially
  has_location(rob1, a1).
  -in_hand(rob1, ds1).
  has_location(ds1, a4).
  -is_open(d2).
  -locked(d2).
  has_location(t1, a1).
  has_location(t2, a4).
  has_location(c1, a2).
  has_location(p1, a2).

history
  hpd(move(rob1, a2), 0).
  obs(has_location(ds2, a2), false, 1).

goal
  has_location(ds2, a1), -in_hand(rob1, ds2).
