% The prioritised defaults of Sec. 3: nothing is known of where dish ds2 is,
% so by default it is on the table at a2. The robot plans to fetch it from
% there and bring it to the table at a1.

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

goal
  has_location(ds2, a1), -in_hand(rob1, ds2).
