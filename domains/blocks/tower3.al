% Reverse a tower of three blocks: b1 on b2 on b3 on the table becomes
% b3 on b2 on b1 on the table. Shortest plan: 3 steps.

objects
  b1, b2, b3 : block.

initially
  on(b1, b2).
  on(b2, b3).
  on(b3, tab).

goal
  on(b3, b2), on(b2, b1), on(b1, tab).
