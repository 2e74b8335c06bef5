% The Sussman anomaly: c is on a, a and b are on the table; build a on b on c.
% The goal leaves c's support open (it can only be the table). Shortest plan:
% 3 steps (c to the table, b onto c, a onto b).

objects
  a, b, c : block.

initially
  on(c, a).
  on(a, tab).
  on(b, tab).

goal
  on(a, b), on(b, c).
