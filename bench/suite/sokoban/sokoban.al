%* Sokoban: a player walks on the free cells of a grid and pushes boxes, one
   at a time, onto the goal cells. A step is a walk to a neighbouring cell with
   no box, or a push: the player steps onto the neighbouring cell C, whose box
   goes on to the next cell D in the same direction. adj(C1, C2) and
   inline(C1, C2, C3) (three cells in a row) are the instance's map, written by
   bench/suite/generate.py from the level's picture. The hand-written encoding
   is hand.lp beside this file.
*%

sorts
  cell.

statics
  adj(cell, cell).
  inline(cell, cell, cell).
  pushable(cell, cell).           % a box on the first cell can be pushed onto the second

fluents
  basic player(cell).
  basic box(cell).
  defined reach(cell).            % the player stands beside the cell
  defined can_push(cell, cell).   % the player stands in line before the two cells

actions
  agent walk(cell).
  agent push(cell, cell).

laws
  pushable(C, D) if inline(P, C, D).

  walk(C) causes player(C).
  push(C, D) causes player(C).
  push(C, D) causes -box(C).
  push(C, D) causes box(D).

  -player(C2) if player(C1), C1 != C2.
  reach(C) if player(P), adj(P, C).
  can_push(C, D) if player(P), inline(P, C, D).

  impossible walk(C) if -reach(C).
  impossible walk(C) if box(C).
  impossible push(C, D) if -pushable(C, D).
  impossible push(C, D) if -can_push(C, D).
  impossible push(C, D) if -box(C).
  impossible push(C, D) if box(D).
