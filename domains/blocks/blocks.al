%* Blocks world.

   Blocks stand in towers on a single table `tab`. The one agent action put(B, L)
   moves block B onto L, a block or the table. A block can be moved only if it is
   clear (no block on it), it can be put onto another block only if that block is
   clear, never onto itself, and never where it already stands. The table is
   always clear: it has room for any number of blocks.

   "Clear" is the negation of the defined fluent covered(X) ("some block is on
   the block X"). AL has no default negation, so clear(X) itself cannot be
   defined positively; the executability conditions use covered instead.

   The blocks are declared by each instance (scenario file), not here; this file
   declares only the table. Instances: tower3.al, sussman.al, tower5_reverse.al,
   tower7_build.al, solved4.al.
*%

sorts
  thing.
  block, table :: thing.

objects
  tab : table.

fluents
  basic on(block, thing).        % on(B, L): block B stands directly on L
  defined covered(thing).        % covered(X): X is a block with a block on it

actions
  agent put(block, thing).       % put(B, L): move B onto L

laws
  % effect
  put(B, L) causes on(B, L).

  % a block stands on exactly one thing ...
  -on(B, L2) if on(B, L1), L1 != L2.
  % ... and at most one block stands on a block (the table has unlimited room)
  -on(B2, X) if on(B1, X), B1 != B2, block(X).

  % covered; the table is never covered
  covered(X) if on(B, X), block(X).

  % executability
  impossible put(B, L) if covered(B).      % only a clear block can be moved
  impossible put(B, L) if covered(L).      % only onto a clear block (or the table)
  impossible put(B, B).                    % not onto itself
  impossible put(B, L) if on(B, L).        % not where it already stands
