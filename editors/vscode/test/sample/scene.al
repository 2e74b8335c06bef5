% The scenario half of domain.al's sample.

initially
  -on(b1, b2).

history
  hpd(put(b1, rob1), 0).
  obs(on(b1, rob1), true, 1).
  obs(covered(b2), false, 1).

goal
  on(b2, b1).
