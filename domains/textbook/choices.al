% Where the two semantics of CR rules differ (see docs/language.md): with r1
% alone, or r2 and r3 together, the constraints hold. Cardinality-minimal: {r1};
% subset-minimal: {r1} and {r2, r3}.

statics
  a.
  b.
  c.

laws
  r1: a :+ .
  r2: b :+ .
  r3: c :+ .
  false if -a, -b.
  false if -a, -c.
