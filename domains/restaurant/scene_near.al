% Example 2 of the paper, closer: ob1 is medium-sized and white, has four
% wheels, and stands in the dining room. Only one interpretation is left:
% ob1 is a table (chairs have no wheels).

objects
  ob1 : object.

initially
  has_size(ob1, medium).
  has_color(ob1, white).
  has_wheels(ob1, 4).
  has_location(ob1, dining).
