%* Grid visiting (the IPC-2018 "visitall" domain): a robot walks between
   neighbouring cells of a grid with walls and must visit every target cell.
   The instances (visit_*.al, written by bench/suite/generate.py from the
   grid's picture) start the robot at one cell, which is visited. The
   hand-written encoding is hand.lp beside this file.
*%

sorts
  cell.

statics
  adj(cell, cell).

fluents
  basic at(cell).
  basic visited(cell).
  defined near(cell).            % the robot is on a neighbour of the cell

actions
  agent move(cell).

laws
  move(C) causes at(C).
  move(C) causes visited(C).
  -at(C2) if at(C1), C1 != C2.

  near(C) if at(P), adj(P, C).

  impossible move(C) if -near(C).
