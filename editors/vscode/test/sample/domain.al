%* Every construct of AL, once, for tests/test_editors.py: the TextMate and Vim
   grammars must give each its scope. It is real AL: the test compiles it with scene.al. *%
sorts
  thing.
  robot, box :: thing.
  level = 0..3.
  depth = -2..2.

objects
  rob1 : robot.
  b1, b2 : box.

statics
  heavy(box).
  tilt(box, depth).

fluents
  basic on(box, thing).
  basic charge(robot, level).
  defined covered(thing).
  basic aimed : box.
  basic stacked(box) : thing.
  defined bare(thing).

actions
  agent put(box, thing).
  exogenous drop(box).
  agent charge_up(robot).

laws
  tilt(b1, 1).
  put(B, T) causes on(B, T) if -heavy(B).        % a causal law
  covered(T) if on(B, T).
  bare(T) if thing(T), not covered(T).          % `not`: default negation
  -on(B, T2) if on(B, T1), T1 != T2.
  impossible put(B, T) if covered(B).
  impossible put(B, _) if on(_, B).              % `_`: a variable of its own
  impossible put(B, T), drop(B).
  false if charge(R, L), L < 1 + 0 * 2 - 1.
  false if charge(R, L), |L - 3| / 2 > L \ 2.
  guess: heavy(B) :+ box(B).
  full(R): initially charge(R, 3) :+ robot(R).   % a CR rule named over its variable
  drop(B) causes -on(B, T) if tilt(B, D), D > 0, on(B, T).
  charge_up(R) causes charge(R, 3).

defaults
  light: -heavy(B) if box(B) unless heavy(B).
  start: initially on(B, T) if box(B), T = rob1.
  prefer light over start.
  plain firm: -heavy(B) if box(B), not tilt(B, 1).   % no CR rule of its own
  except firm(b1).                                  % firm does not apply to b1
