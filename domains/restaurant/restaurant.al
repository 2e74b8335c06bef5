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
% - The paper's pickup condition (robot and object at different locations) is
%   stated at the level of places, as "the object is not at the robot's place":
%   an object known only to be in a room (the kitchen) is not within reach.
% - The paper's `locked` (Statement 5) is an exogenous action `lock(D)` with a
%   basic fluent `locked(D)`; `open` has its effect only on an unlocked door,
%   which is the paper's abnormality axiom with `ab(D)` read as `locked(D)`.
%   A person can unlock the door when the robot asks (`ask_unlock`).
% - The paper's other exogenous action, `moved_from(P, L)` with
%     -has_location(P, L) if moved_from(P, L), has_location(P, L).
%   is `move_person(P, A)`: the person walks to area A. With uniqueness among
%   places the person is then no longer at the old place, and is somewhere: a
%   person not found where expected is explained by where they may have gone.
% - Example 2's attributes (colour, size, wheels) are defined fluents: they
%   follow from an object's class, so an observed attribute is a reality check
%   that only a class assignment can satisfy. Classes are objects of the sort
%   `class`; `table`, `chair` and `dish` name both a sort and a class.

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
  class.                      % classes of objects, for explaining what is seen (Example 2)
  color.
  size.
  wheel_count = 0..4.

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
  table, chair, dish, furniture : class.
  white, brown : color.
  small, medium, large : size.

statics
  connected(location, location).
  belongs(location, location).
  is_a(object, class).        % an instance of a class
  subclass(class, class).
  member(object, class).      % is_a, applied up the class hierarchy
  class_known(object).

fluents
  basic has_location(thing, location).
  basic in_hand(robot, object).
  basic is_open(door).
  basic locked(door).
  basic located(robot, person).
  defined can_move(robot, location).
  defined has_color(object, color).
  defined has_size(object, size).
  defined has_wheels(object, wheel_count).

actions
  agent move(robot, location).
  agent pickup(robot, object).
  agent putdown(robot, object).
  agent open(robot, door).
  agent seat_person(robot, person, table).
  agent search_person(robot, area).
  agent ask_unlock(robot, door).
  exogenous lock(door).
  exogenous move_person(person, area).   % adapted: the paper's moved_from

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
  move_person(P, A) causes has_location(P, A).

  % --- state constraints
  has_location(O, L) if has_location(R, L), in_hand(R, O).
  has_location(Th, L2) if has_location(Th, L1), belongs(L1, L2).
  -has_location(Th, L2) if has_location(Th, L1), place(L1), place(L2), L1 != L2.   % adapted
  -has_location(Th, R2) if has_location(Th, R1), room(R1), room(R2), R1 != R2.     % adapted
  -has_location(Th, F2) if has_location(Th, F1), floor(F1), floor(F2), F1 != F2.   % adapted
  -has_location(Th, R) if has_location(Th, D), door(D), room(R).   % a door lies between rooms
  -in_hand(R, O2) if in_hand(R, O1), O1 != O2.           % one object in hand at a time
  -in_hand(R, T) if robot(R), table(T).                  % furniture is not carried
  -in_hand(R, C) if robot(R), chair(C).
  can_move(R, L2) if has_location(R, L1), connected(L1, L2).

  % --- executability conditions
  impossible move(R, L) if has_location(R, L).
  impossible move(R, L) if -can_move(R, L).
  impossible move(R, L) if has_location(R, D), -is_open(D), L != D.  % no passing a closed door
  impossible pickup(R, O) if has_location(R, L), -has_location(O, L), place(L).  % adapted
  impossible pickup(R, O) if in_hand(R, O).
  impossible pickup(R, O) if in_hand(R, O2).
  impossible putdown(R, O) if -in_hand(R, O).
  impossible open(R, D) if is_open(D).
  impossible open(R, D) if -has_location(R, D).          % the robot must be at the door
  impossible ask_unlock(R, D) if -locked(D).
  impossible ask_unlock(R, D) if -has_location(R, D).
  impossible search_person(R, A) if -has_location(R, A).
  impossible seat_person(R, P, T) if -located(R, P).
  impossible seat_person(R, P, T) if has_location(R, L), -has_location(P, L), place(L).
  impossible seat_person(R, P, T) if has_location(P, L), has_location(T, L), place(L).
  impossible move_person(P, A) if has_location(P, A).

  % --- classes and attributes (Example 2, Statements 6 and 7)
  subclass(table, furniture).
  subclass(chair, furniture).
  is_a(O, table) if table(O).
  is_a(O, chair) if chair(O).
  is_a(O, dish) if dish(O).
  member(O, C) if is_a(O, C).
  member(O, C2) if member(O, C1), subclass(C1, C2).
  class_known(O) if is_a(O, C).
  has_color(O, white) if member(O, table).
  has_size(O, medium) if member(O, table).
  has_wheels(O, 4) if member(O, table), -has_location(O, kitchen).   % tables have wheels, except in the kitchen
  has_color(O, white) if member(O, chair).
  has_size(O, medium) if member(O, chair).
  has_wheels(O, 0) if member(O, chair).
  has_color(O, white) if member(O, dish).
  has_size(O, small) if member(O, dish).
  has_wheels(O, 0) if member(O, dish).
  false if object(O), -class_known(O).     % reality check: every object has a class
  classify: is_a(O, C) :+ object(O).        % CR rule: assign a class to restore consistency

defaults
  % Dishes to be delivered are typically on the table by the door, at a2; if they
  % are not there, they are still in the kitchen (Sec. 3).
  dish_at_table: initially has_location(D, a2) if dish(D).
  dish_in_kitchen: initially has_location(D, kitchen) if dish(D).
  prefer dish_at_table over dish_in_kitchen.
