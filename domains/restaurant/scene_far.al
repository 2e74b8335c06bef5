% Example 2 of the paper, from a distance: the robot sees an object ob1 that is
% medium-sized and white, and cannot tell its class. Two interpretations
% explain what it sees: ob1 is a table, or ob1 is a chair.

objects
  ob1 : object.

initially
  has_size(ob1, medium).
  has_color(ob1, white).
