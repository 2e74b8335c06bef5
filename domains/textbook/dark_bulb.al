% The agent closed the switch and the bulb stayed dark. Minimal explanations:
% the bulb broke, or the power failed (2); every explanation also counts both
% together (3).

initially
  -closed(s1).
  -broken(b1).
  power_on.

history
  hpd(close(s1), 0).
  obs(lit(b1), false, 1).
