%* Gripper (the IPC-1998 domain): a robot with two grippers carries balls from
   one room to another. The instances (gripper_N.al and
   gripper_N_R.al, written by bench/suite/generate.py) spread N balls over every
   room but the last of R rooms (2 unless given), the robot in the first, and
   ask for every ball in the last.

   A ball is at one place: a room, or a gripper that holds it. The hand-written
   encoding is hand.lp beside this file.
*%

sorts
  place.
  room, gripper :: place.
  ball.

fluents
  basic robby(room).             % the robot is in the room
  basic loc(ball, place).        % the ball lies in the room, or is held by the gripper
  defined busy(gripper).         % the gripper holds a ball

actions
  agent move(room).
  agent pick(ball, gripper).
  agent drop(ball, gripper).

laws
  move(R) causes robby(R).
  pick(B, G) causes loc(B, G).
  drop(B, G) causes loc(B, R) if robby(R).

  -robby(R2) if robby(R1), R1 != R2.
  -loc(B, P2) if loc(B, P1), P1 != P2.                 % a ball is at one place ...
  -loc(B2, G) if loc(B1, G), B1 != B2, gripper(G).     % ... and a gripper holds one ball
  busy(G) if loc(B, G).

  impossible move(R) if robby(R).
  impossible pick(B, G) if busy(G).
  impossible pick(B, G) if loc(B, R), room(R), -robby(R).
  impossible pick(B, G) if loc(B, G2), gripper(G2).
  impossible drop(B, G) if -loc(B, G).
