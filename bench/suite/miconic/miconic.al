%* Miconic (the IPC-2000 elevator domain, STRIPS version): a lift serves
   passengers, each waiting at the floor of its origin for the floor of its
   destination. The lift goes to any floor in one step; a passenger boards at
   their origin and departs at their destination. The instances
   (miconic_F_P.al, written by bench/suite/generate.py) have F floors and P
   passengers. The hand-written encoding is hand.lp beside this file.
*%

sorts
  floor.
  passenger.

statics
  origin(passenger, floor).
  destin(passenger, floor).

fluents
  basic lift(floor).             % the lift is at the floor
  basic boarded(passenger).
  basic served(passenger).

actions
  agent go(floor).
  agent board(passenger).
  agent depart(passenger).

laws
  go(F) causes lift(F).
  board(P) causes boarded(P).
  depart(P) causes served(P).
  depart(P) causes -boarded(P).

  -lift(F2) if lift(F1), F1 != F2.

  impossible go(F) if lift(F).
  impossible board(P) if boarded(P).
  impossible board(P) if served(P).
  impossible board(P) if origin(P, F), -lift(F).
  impossible depart(P) if -boarded(P).
  impossible depart(P) if destin(P, F), -lift(F).
