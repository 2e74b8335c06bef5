% The robot waiter of Colaco and Sridharan, "Mixed Logical and Probabilistic
% Reasoning for Planning and Explanation Generation in Robotics", Sec. 3.
%
% The map of Example 1: areas a1 and a2 belong to the dining room, a3 and a4 to
% the kitchen; door d2 joins a2 and a3; both rooms are on floor f1.
%
%   a1 -- a2 -- d2 -- a3 -- a4
%   (dining)          (kitchen)
%
% Adaptations of the laws as the paper prints them, each marked "adapted" below:
% - Location uniqueness versus `belongs`: the paper has both
%     -has_location(Th, L2) if has_location(Th, L1), L1 != L2.
%     has_location(Th, L2) if has_location(Th, L1), belongs(L1, L2).
%   which together make every thing in an area inconsistent (it would be in the
%   area and in its room). Here uniqueness holds within each level of the map:
%   among places (areas and doors), among rooms, and among floors.
% - The pickup condition compares locations at the level of places, for the
%   same reason.
% - The paper's `locked` (Statement 5) is an exogenous action `lock(D)` with a
%   basic fluent `locked(D)`; `open` has its effect only on an unlocked door,
%   which is the paper's abnormality axiom with `ab(D)` read as `locked(D)`.

sorts
  entity.
  location, thing :: entity.
  animate, inanimate :: thing.
  person, robot :: animate.
  object :: inanimate.
  room, area, door, floor :: location.
  place :: location.          % the level of the map a thing stands at
  area, door :: place.        % (several parents: an area is a location and a place)
  table, chair, dish :: object.

objects
  rob1 : robot.
  p1 : person.
  dining, kitchen : room.
  f1 : floor.
  a1, a2, a3, a4 : area.
  d2 : door.
  t1, t2 : table.
  c1 : chair.
  ds1 : dish.

statics
  connected(location, location).
  belongs(location, location).

fluents
  basic has_location(thing, location).
  basic in_hand(robot, object).
  basic is_open(door).
  basic locked(door).
  basic located(robot, person).
  defined can_move(robot, location).

actions
  agent move(robot, location).
  agent pickup(robot, object).
  agent putdown(robot, object).
  agent open(robot, door).
  agent seat_person(robot, person, table).
  agent search_person(robot, area).
  agent ask_unlock(robot, door).
  exogenous lock(door).

laws
  % --- the map
  connected(a1, a2).
  connected(a2, d2).
  connected(d2, a3).
  connected(a3, a4).
  connected(X, Y) if connected(Y, X).
  belongs(a1, dining).
  belongs(a2, dining).
  belongs(a3, kitchen).
  belongs(a4, kitchen).
  belongs(dining, f1).
  belongs(kitchen, f1).
  belongs(X, Z) if belongs(X, Y), belongs(Y, Z).

  % --- causal laws
  move(R, L) causes has_location(R, L).
  pickup(R, O) causes in_hand(R, O).
  putdown(R, O) causes -in_hand(R, O).
  open(R, D) causes is_open(D) if -locked(D).           % adapted: Statement 5
  seat_person(R, P, T) causes has_location(P, L) if has_location(T, L).
  search_person(R, A) causes located(R, P) if has_location(P, A).
  ask_unlock(R, D) causes -locked(D).
  lock(D) causes locked(D).
  lock(D) causes -is_open(D).

  % --- state constraints
  has_location(O, L) if has_location(R, L), in_hand(R, O).
  has_location(Th, L2) if has_location(Th, L1), belongs(L1, L2).
  -has_location(Th, L2) if has_location(Th, L1), place(L1), place(L2), L1 != L2.   % adapted
  -has_location(Th, R2) if has_location(Th, R1), room(R1), room(R2), R1 != R2.     % adapted
  -has_location(Th, F2) if has_location(Th, F1), floor(F1), floor(F2), F1 != F2.   % adapted
  -in_hand(R, O2) if in_hand(R, O1), O1 != O2.           % one object in hand at a time
  can_move(R, L2) if has_location(R, L1), connected(L1, L2).

  % --- executability conditions
  impossible move(R, L) if has_location(R, L).
  impossible move(R, L) if -can_move(R, L).
  impossible move(R, L) if has_location(R, D), -is_open(D), L != D.  % no passing a closed door
  impossible pickup(R, O) if has_location(R, L1), has_location(O, L2), place(L1), place(L2), L1 != L2.  % adapted
  impossible pickup(R, O) if in_hand(R, O).
  impossible pickup(R, O) if in_hand(R, O2).
  impossible putdown(R, O) if -in_hand(R, O).
  impossible open(R, D) if is_open(D).
  impossible open(R, D) if -has_location(R, D).          % the robot must be at the door
  impossible ask_unlock(R, D) if -locked(D).
  impossible ask_unlock(R, D) if -has_location(R, D).
  impossible search_person(R, A) if -has_location(R, A).
  impossible seat_person(R, P, T) if -located(R, P).
  impossible seat_person(R, P, T) if has_location(R, L1), has_location(P, L2), place(L1), place(L2), L1 != L2.
  impossible seat_person(R, P, T) if has_location(P, L), has_location(T, L), place(L).
