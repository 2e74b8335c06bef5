% A circuit of the diagnosis chapters of Gelfond and Kahl: closing switch s1
% lights bulb b1 if the bulb is intact and the power is on. Two exogenous faults
% can explain a dark bulb: the bulb breaks, or the power fails.

sorts
  switch.
  bulb.

objects
  s1 : switch.
  b1 : bulb.

fluents
  basic closed(switch).
  basic broken(bulb).
  basic power_on.
  defined lit(bulb).

actions
  agent close(switch).
  agent replace(bulb).
  exogenous break(bulb).
  exogenous power_failure.

laws
  close(S) causes closed(S).
  replace(B) causes -broken(B).
  break(B) causes broken(B).
  power_failure causes -power_on.
  lit(B) if closed(S), -broken(B), power_on.
  impossible close(S) if closed(S).
  impossible replace(B) if -broken(B).
