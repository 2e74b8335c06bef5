% A goal that already holds in the initial state: the shortest plan is empty
% (0 steps). Towers (bottom first): b2 b1 / b4 b3.

objects
  b1, b2, b3, b4 : block.

initially
  on(b2, tab).
  on(b1, b2).
  on(b4, tab).
  on(b3, b4).

goal
  on(b1, b2), on(b3, b4), on(b4, tab).
