% Syntax errors of the kinds a domain author makes, each reported in one run.
sorts
  thing.
fluents
  basic at(thing)
actions
  agent go(thing).
laws
  go(X) causes at(X) :- ready.
  at(X) if , at(X).
