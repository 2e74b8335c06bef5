% Reverse a tower of five blocks: b1 on b2 on b3 on b4 on b5 on the table becomes
% b5 on b4 on b3 on b2 on b1 on the table. Shortest plan: 5 steps.

objects
  b1, b2, b3, b4, b5 : block.

initially
  on(b1, b2).
  on(b2, b3).
  on(b3, b4).
  on(b4, b5).
  on(b5, tab).

goal
  on(b1, tab), on(b2, b1), on(b3, b2), on(b4, b3), on(b5, b4).
