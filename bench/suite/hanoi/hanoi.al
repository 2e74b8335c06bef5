%* Towers of Hanoi: discs on pegs, one disc moved at a time from the top of a
   stack onto a peg or a larger disc. The instances (hanoi_P_N.al, written by
   bench/suite/generate.py) have P pegs and N discs, all on the first peg, to
   be stacked on the last; fits(D, P) says the disc D may stand on P. The
   hand-written encoding is hand.lp beside this file.
*%

sorts
  place.
  disc, peg :: place.

statics
  fits(disc, place).             % the disc may stand on the peg or disc

fluents
  basic on(disc, place).         % the disc stands directly on the place
  defined covered(place).        % a disc stands on the place

actions
  agent move(disc, place).

laws
  fits(D, P) if peg(P).

  move(D, P) causes on(D, P).
  -on(D, P2) if on(D, P1), P1 != P2.     % a disc stands on one place ...
  -on(D2, P) if on(D1, P), D1 != D2.     % ... and at most one disc on a place
  covered(P) if on(D, P).

  impossible move(D, P) if covered(D).
  impossible move(D, P) if covered(P).
  impossible move(D, P) if on(D, P).
  impossible move(D, P) if -fits(D, P).
