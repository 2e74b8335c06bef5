% Example 2 of the paper, as a task: the robot is in the kitchen at a3 with dish
% ds1 in hand, to be put down at a1 in the dining room, through the open door d2.
% An object ob1 of unknown class stands somewhere; on the way the robot sees it
% (worlds/scene.toml: from the dining room its size and colour, at a1 its
% wheels). Shortest plan:
%   move(rob1,d2), move(rob1,a2), move(rob1,a1), putdown(rob1,ds1).

objects
  ob1 : object.

initially
  has_location(rob1, a3).
  in_hand(rob1, ds1).
  is_open(d2).
  -locked(d2).
  has_location(t1, a1).
  has_location(t2, a4).
  has_location(c1, a2).
  has_location(p1, a2).

goal
  has_location(ds1, a1), -in_hand(rob1, ds1).
