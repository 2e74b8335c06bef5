% Visit every target x, from @ (bench/suite/generate.py):
% ##########
% #x..#...x#
% #.#...#..#
% #..x#@#.x#
% #.#...#..#
% #x..#...x#
% #...#.x..#
% ##########

objects
  c1_1, c1_2, c1_3, c1_5, c1_6, c1_7, c1_8, c2_1, c2_3, c2_4, c2_5, c2_7, c2_8, c3_1, c3_2, c3_3, c3_5, c3_7, c3_8, c4_1, c4_3, c4_4, c4_5, c4_7, c4_8, c5_1, c5_2, c5_3, c5_5, c5_6, c5_7, c5_8, c6_1, c6_2, c6_3, c6_5, c6_6, c6_7, c6_8 : cell.

laws
  adj(c1_1, c1_2).
  adj(c1_1, c2_1).
  adj(c1_2, c1_3).
  adj(c1_2, c1_1).
  adj(c1_3, c2_3).
  adj(c1_3, c1_2).
  adj(c1_5, c1_6).
  adj(c1_5, c2_5).
  adj(c1_6, c1_7).
  adj(c1_6, c1_5).
  adj(c1_7, c1_8).
  adj(c1_7, c2_7).
  adj(c1_7, c1_6).
  adj(c1_8, c2_8).
  adj(c1_8, c1_7).
  adj(c2_1, c3_1).
  adj(c2_1, c1_1).
  adj(c2_3, c2_4).
  adj(c2_3, c3_3).
  adj(c2_3, c1_3).
  adj(c2_4, c2_5).
  adj(c2_4, c2_3).
  adj(c2_5, c3_5).
  adj(c2_5, c2_4).
  adj(c2_5, c1_5).
  adj(c2_7, c2_8).
  adj(c2_7, c3_7).
  adj(c2_7, c1_7).
  adj(c2_8, c3_8).
  adj(c2_8, c2_7).
  adj(c2_8, c1_8).
  adj(c3_1, c3_2).
  adj(c3_1, c4_1).
  adj(c3_1, c2_1).
  adj(c3_2, c3_3).
  adj(c3_2, c3_1).
  adj(c3_3, c4_3).
  adj(c3_3, c3_2).
  adj(c3_3, c2_3).
  adj(c3_5, c4_5).
  adj(c3_5, c2_5).
  adj(c3_7, c3_8).
  adj(c3_7, c4_7).
  adj(c3_7, c2_7).
  adj(c3_8, c4_8).
  adj(c3_8, c3_7).
  adj(c3_8, c2_8).
  adj(c4_1, c5_1).
  adj(c4_1, c3_1).
  adj(c4_3, c4_4).
  adj(c4_3, c5_3).
  adj(c4_3, c3_3).
  adj(c4_4, c4_5).
  adj(c4_4, c4_3).
  adj(c4_5, c5_5).
  adj(c4_5, c4_4).
  adj(c4_5, c3_5).
  adj(c4_7, c4_8).
  adj(c4_7, c5_7).
  adj(c4_7, c3_7).
  adj(c4_8, c5_8).
  adj(c4_8, c4_7).
  adj(c4_8, c3_8).
  adj(c5_1, c5_2).
  adj(c5_1, c6_1).
  adj(c5_1, c4_1).
  adj(c5_2, c5_3).
  adj(c5_2, c6_2).
  adj(c5_2, c5_1).
  adj(c5_3, c6_3).
  adj(c5_3, c5_2).
  adj(c5_3, c4_3).
  adj(c5_5, c5_6).
  adj(c5_5, c6_5).
  adj(c5_5, c4_5).
  adj(c5_6, c5_7).
  adj(c5_6, c6_6).
  adj(c5_6, c5_5).
  adj(c5_7, c5_8).
  adj(c5_7, c6_7).
  adj(c5_7, c5_6).
  adj(c5_7, c4_7).
  adj(c5_8, c6_8).
  adj(c5_8, c5_7).
  adj(c5_8, c4_8).
  adj(c6_1, c6_2).
  adj(c6_1, c5_1).
  adj(c6_2, c6_3).
  adj(c6_2, c6_1).
  adj(c6_2, c5_2).
  adj(c6_3, c6_2).
  adj(c6_3, c5_3).
  adj(c6_5, c6_6).
  adj(c6_5, c5_5).
  adj(c6_6, c6_7).
  adj(c6_6, c6_5).
  adj(c6_6, c5_6).
  adj(c6_7, c6_8).
  adj(c6_7, c6_6).
  adj(c6_7, c5_7).
  adj(c6_8, c6_7).
  adj(c6_8, c5_8).

initially
  at(c3_5).
  -visited(c1_1).
  -visited(c1_2).
  -visited(c1_3).
  -visited(c1_5).
  -visited(c1_6).
  -visited(c1_7).
  -visited(c1_8).
  -visited(c2_1).
  -visited(c2_3).
  -visited(c2_4).
  -visited(c2_5).
  -visited(c2_7).
  -visited(c2_8).
  -visited(c3_1).
  -visited(c3_2).
  -visited(c3_3).
  visited(c3_5).
  -visited(c3_7).
  -visited(c3_8).
  -visited(c4_1).
  -visited(c4_3).
  -visited(c4_4).
  -visited(c4_5).
  -visited(c4_7).
  -visited(c4_8).
  -visited(c5_1).
  -visited(c5_2).
  -visited(c5_3).
  -visited(c5_5).
  -visited(c5_6).
  -visited(c5_7).
  -visited(c5_8).
  -visited(c6_1).
  -visited(c6_2).
  -visited(c6_3).
  -visited(c6_5).
  -visited(c6_6).
  -visited(c6_7).
  -visited(c6_8).

goal
  visited(c1_1).
  visited(c1_8).
  visited(c3_3).
  visited(c3_8).
  visited(c5_1).
  visited(c5_8).
  visited(c6_6).
