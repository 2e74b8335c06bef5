% Seven blocks in three towers (bottom first): b3 b1 b6 / b2 b5 / b7 b4.
% Goal: one tower b1 b2 b3 b4 b5 b6 b7 (b1 on the table, b7 on top).
% Shortest plan: 9 steps.

objects
  b1, b2, b3, b4, b5, b6, b7 : block.

initially
  on(b3, tab).
  on(b1, b3).
  on(b6, b1).
  on(b2, tab).
  on(b5, b2).
  on(b7, tab).
  on(b4, b7).

goal
  on(b1, tab), on(b2, b1), on(b3, b2), on(b4, b3), on(b5, b4), on(b6, b5), on(b7, b6).
