% A guest who wandered into the kitchen: p1 is at a3, behind the closed door d2;
% the robot is at a1 by table t1, where the guest is to sit. Shortest plan (6):
%   move(rob1,a2), move(rob1,d2), open(rob1,d2), move(rob1,a3),
%   search_person(rob1,a3), seat_person(rob1,p1,t1).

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
  has_location(p1, a3).

goal
  has_location(p1, L), has_location(t1, L), place(L).
