% A Sokoban level (bench/suite/generate.py):
% #########
% #   #   #
% # $   $ #
% #  #.#  #
% # .$@$. #
% #   .   #
% #########

objects
  c1_1, c1_2, c1_3, c1_5, c1_6, c1_7, c2_1, c2_2, c2_3, c2_4, c2_5, c2_6, c2_7, c3_1, c3_2, c3_4, c3_6, c3_7, c4_1, c4_2, c4_3, c4_4, c4_5, c4_6, c4_7, c5_1, c5_2, c5_3, c5_4, c5_5, c5_6, c5_7 : cell.

laws
  adj(c1_1, c1_2).
  adj(c1_1, c2_1).
  adj(c1_2, c1_3).
  adj(c1_2, c2_2).
  adj(c1_2, c1_1).
  adj(c1_3, c2_3).
  adj(c1_3, c1_2).
  adj(c1_5, c1_6).
  adj(c1_5, c2_5).
  adj(c1_6, c1_7).
  adj(c1_6, c2_6).
  adj(c1_6, c1_5).
  adj(c1_7, c2_7).
  adj(c1_7, c1_6).
  adj(c2_1, c2_2).
  adj(c2_1, c3_1).
  adj(c2_1, c1_1).
  adj(c2_2, c2_3).
  adj(c2_2, c3_2).
  adj(c2_2, c2_1).
  adj(c2_2, c1_2).
  adj(c2_3, c2_4).
  adj(c2_3, c2_2).
  adj(c2_3, c1_3).
  adj(c2_4, c2_5).
  adj(c2_4, c3_4).
  adj(c2_4, c2_3).
  adj(c2_5, c2_6).
  adj(c2_5, c2_4).
  adj(c2_5, c1_5).
  adj(c2_6, c2_7).
  adj(c2_6, c3_6).
  adj(c2_6, c2_5).
  adj(c2_6, c1_6).
  adj(c2_7, c3_7).
  adj(c2_7, c2_6).
  adj(c2_7, c1_7).
  adj(c3_1, c3_2).
  adj(c3_1, c4_1).
  adj(c3_1, c2_1).
  adj(c3_2, c4_2).
  adj(c3_2, c3_1).
  adj(c3_2, c2_2).
  adj(c3_4, c4_4).
  adj(c3_4, c2_4).
  adj(c3_6, c3_7).
  adj(c3_6, c4_6).
  adj(c3_6, c2_6).
  adj(c3_7, c4_7).
  adj(c3_7, c3_6).
  adj(c3_7, c2_7).
  adj(c4_1, c4_2).
  adj(c4_1, c5_1).
  adj(c4_1, c3_1).
  adj(c4_2, c4_3).
  adj(c4_2, c5_2).
  adj(c4_2, c4_1).
  adj(c4_2, c3_2).
  adj(c4_3, c4_4).
  adj(c4_3, c5_3).
  adj(c4_3, c4_2).
  adj(c4_4, c4_5).
  adj(c4_4, c5_4).
  adj(c4_4, c4_3).
  adj(c4_4, c3_4).
  adj(c4_5, c4_6).
  adj(c4_5, c5_5).
  adj(c4_5, c4_4).
  adj(c4_6, c4_7).
  adj(c4_6, c5_6).
  adj(c4_6, c4_5).
  adj(c4_6, c3_6).
  adj(c4_7, c5_7).
  adj(c4_7, c4_6).
  adj(c4_7, c3_7).
  adj(c5_1, c5_2).
  adj(c5_1, c4_1).
  adj(c5_2, c5_3).
  adj(c5_2, c5_1).
  adj(c5_2, c4_2).
  adj(c5_3, c5_4).
  adj(c5_3, c5_2).
  adj(c5_3, c4_3).
  adj(c5_4, c5_5).
  adj(c5_4, c5_3).
  adj(c5_4, c4_4).
  adj(c5_5, c5_6).
  adj(c5_5, c5_4).
  adj(c5_5, c4_5).
  adj(c5_6, c5_7).
  adj(c5_6, c5_5).
  adj(c5_6, c4_6).
  adj(c5_7, c5_6).
  adj(c5_7, c4_7).
  inline(c1_1, c1_2, c1_3).
  inline(c1_1, c2_1, c3_1).
  inline(c1_2, c2_2, c3_2).
  inline(c1_3, c1_2, c1_1).
  inline(c1_5, c1_6, c1_7).
  inline(c1_6, c2_6, c3_6).
  inline(c1_7, c2_7, c3_7).
  inline(c1_7, c1_6, c1_5).
  inline(c2_1, c2_2, c2_3).
  inline(c2_1, c3_1, c4_1).
  inline(c2_2, c2_3, c2_4).
  inline(c2_2, c3_2, c4_2).
  inline(c2_3, c2_4, c2_5).
  inline(c2_3, c2_2, c2_1).
  inline(c2_4, c2_5, c2_6).
  inline(c2_4, c3_4, c4_4).
  inline(c2_4, c2_3, c2_2).
  inline(c2_5, c2_6, c2_7).
  inline(c2_5, c2_4, c2_3).
  inline(c2_6, c3_6, c4_6).
  inline(c2_6, c2_5, c2_4).
  inline(c2_7, c3_7, c4_7).
  inline(c2_7, c2_6, c2_5).
  inline(c3_1, c4_1, c5_1).
  inline(c3_1, c2_1, c1_1).
  inline(c3_2, c4_2, c5_2).
  inline(c3_2, c2_2, c1_2).
  inline(c3_4, c4_4, c5_4).
  inline(c3_6, c4_6, c5_6).
  inline(c3_6, c2_6, c1_6).
  inline(c3_7, c4_7, c5_7).
  inline(c3_7, c2_7, c1_7).
  inline(c4_1, c4_2, c4_3).
  inline(c4_1, c3_1, c2_1).
  inline(c4_2, c4_3, c4_4).
  inline(c4_2, c3_2, c2_2).
  inline(c4_3, c4_4, c4_5).
  inline(c4_3, c4_2, c4_1).
  inline(c4_4, c4_5, c4_6).
  inline(c4_4, c4_3, c4_2).
  inline(c4_4, c3_4, c2_4).
  inline(c4_5, c4_6, c4_7).
  inline(c4_5, c4_4, c4_3).
  inline(c4_6, c4_5, c4_4).
  inline(c4_6, c3_6, c2_6).
  inline(c4_7, c4_6, c4_5).
  inline(c4_7, c3_7, c2_7).
  inline(c5_1, c5_2, c5_3).
  inline(c5_1, c4_1, c3_1).
  inline(c5_2, c5_3, c5_4).
  inline(c5_2, c4_2, c3_2).
  inline(c5_3, c5_4, c5_5).
  inline(c5_3, c5_2, c5_1).
  inline(c5_4, c5_5, c5_6).
  inline(c5_4, c5_3, c5_2).
  inline(c5_4, c4_4, c3_4).
  inline(c5_5, c5_6, c5_7).
  inline(c5_5, c5_4, c5_3).
  inline(c5_6, c5_5, c5_4).
  inline(c5_6, c4_6, c3_6).
  inline(c5_7, c5_6, c5_5).
  inline(c5_7, c4_7, c3_7).

initially
  player(c4_4).
  -box(c1_1).
  -box(c1_2).
  -box(c1_3).
  -box(c1_5).
  -box(c1_6).
  -box(c1_7).
  -box(c2_1).
  box(c2_2).
  -box(c2_3).
  -box(c2_4).
  -box(c2_5).
  box(c2_6).
  -box(c2_7).
  -box(c3_1).
  -box(c3_2).
  -box(c3_4).
  -box(c3_6).
  -box(c3_7).
  -box(c4_1).
  -box(c4_2).
  box(c4_3).
  -box(c4_4).
  box(c4_5).
  -box(c4_6).
  -box(c4_7).
  -box(c5_1).
  -box(c5_2).
  -box(c5_3).
  -box(c5_4).
  -box(c5_5).
  -box(c5_6).
  -box(c5_7).

goal
  box(c3_4).
  box(c4_2).
  box(c4_6).
  box(c5_4).
