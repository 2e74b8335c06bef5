% Example 1 of the paper, as it unfolded: the robot moved to a2 and to the door
% d2 and tried to open it, but then observed d2 still closed. Unknown to the
% robot, a person had locked the door. `alc explain` finds the locking of d2
% (at step 0 or 1, before the attempt to open it); `alc plan` then asks a person
% to unlock the door and finishes the task from step 3.

initially
  has_location(rob1, a1).
  in_hand(rob1, ds1).
  -is_open(d2).
  -locked(d2).
  has_location(t1, a1).
  has_location(t2, a4).
  has_location(c1, a2).
  has_location(p1, a2).

history
  hpd(move(rob1, a2), 0).
  hpd(move(rob1, d2), 1).
  hpd(open(rob1, d2), 2).
  obs(is_open(d2), false, 3).

goal
  has_location(ds1, a3), -in_hand(rob1, ds1).
