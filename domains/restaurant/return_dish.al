% Example 1 of the paper: return dish ds1 from the dining room to area a3 of the
% kitchen. The robot is at a1 with ds1 in hand; door d2 is closed (and, as far
% as the robot knows, not locked). The shortest plan is
%   move(rob1,a2), move(rob1,d2), open(rob1,d2), move(rob1,a3), putdown(rob1,ds1).

initially
  has_location(rob1, a1).
  in_hand(rob1, ds1).
  -is_open(d2).
  -locked(d2).
  has_location(t1, a1).
  has_location(t2, a4).
  has_location(c1, a2).
  has_location(p1, a2).

goal
  has_location(ds1, a3), -in_hand(rob1, ds1).
