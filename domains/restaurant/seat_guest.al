% Seating a person at a table: guest p1 waits at a1, by the entrance of the dining
% room; the robot is at a2, by table t1. The robot has to find the guest first
% (search_person), and can seat them only where it is with them. Shortest plan:
%   move(rob1,a1), search_person(rob1,a1), seat_person(rob1,p1,t1).

initially
  has_location(rob1, a2).
  -in_hand(rob1, ds1).                  % the robot's hand is empty
  has_location(ds1, a4).
  -located(rob1, p1).
  -is_open(d2).
  -locked(d2).
  has_location(t1, a2).
  has_location(t2, a4).
  has_location(c1, a2).
  has_location(p1, a1).

goal
  has_location(p1, L), has_location(t1, L), place(L).    % p1 is where table t1 is
