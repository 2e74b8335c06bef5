% Visit every target x, from @ (bench/suite/generate.py):
% #############
% #x...#....x.#
% #.#.....#...#
% #...x#x....x#
% #.#..@..#.x.#
% #x...#...#..#
% #..x...#...x#
% #x...#....x.#
% #############

objects
  c1_1, c1_2, c1_3, c1_4, c1_6, c1_7, c1_8, c1_9, c1_10, c1_11, c2_1, c2_3, c2_4, c2_5, c2_6, c2_7, c2_9, c2_10, c2_11, c3_1, c3_2, c3_3, c3_4, c3_6, c3_7, c3_8, c3_9, c3_10, c3_11, c4_1, c4_3, c4_4, c4_5, c4_6, c4_7, c4_9, c4_10, c4_11, c5_1, c5_2, c5_3, c5_4, c5_6, c5_7, c5_8, c5_10, c5_11, c6_1, c6_2, c6_3, c6_4, c6_5, c6_6, c6_8, c6_9, c6_10, c6_11, c7_1, c7_2, c7_3, c7_4, c7_6, c7_7, c7_8, c7_9, c7_10, c7_11 : cell.

laws
  adj(c1_1, c1_2).
  adj(c1_1, c2_1).
  adj(c1_2, c1_3).
  adj(c1_2, c1_1).
  adj(c1_3, c1_4).
  adj(c1_3, c2_3).
  adj(c1_3, c1_2).
  adj(c1_4, c2_4).
  adj(c1_4, c1_3).
  adj(c1_6, c1_7).
  adj(c1_6, c2_6).
  adj(c1_7, c1_8).
  adj(c1_7, c2_7).
  adj(c1_7, c1_6).
  adj(c1_8, c1_9).
  adj(c1_8, c1_7).
  adj(c1_9, c1_10).
  adj(c1_9, c2_9).
  adj(c1_9, c1_8).
  adj(c1_10, c1_11).
  adj(c1_10, c2_10).
  adj(c1_10, c1_9).
  adj(c1_11, c2_11).
  adj(c1_11, c1_10).
  adj(c2_1, c3_1).
  adj(c2_1, c1_1).
  adj(c2_3, c2_4).
  adj(c2_3, c3_3).
  adj(c2_3, c1_3).
  adj(c2_4, c2_5).
  adj(c2_4, c3_4).
  adj(c2_4, c2_3).
  adj(c2_4, c1_4).
  adj(c2_5, c2_6).
  adj(c2_5, c2_4).
  adj(c2_6, c2_7).
  adj(c2_6, c3_6).
  adj(c2_6, c2_5).
  adj(c2_6, c1_6).
  adj(c2_7, c3_7).
  adj(c2_7, c2_6).
  adj(c2_7, c1_7).
  adj(c2_9, c2_10).
  adj(c2_9, c3_9).
  adj(c2_9, c1_9).
  adj(c2_10, c2_11).
  adj(c2_10, c3_10).
  adj(c2_10, c2_9).
  adj(c2_10, c1_10).
  adj(c2_11, c3_11).
  adj(c2_11, c2_10).
  adj(c2_11, c1_11).
  adj(c3_1, c3_2).
  adj(c3_1, c4_1).
  adj(c3_1, c2_1).
  adj(c3_2, c3_3).
  adj(c3_2, c3_1).
  adj(c3_3, c3_4).
  adj(c3_3, c4_3).
  adj(c3_3, c3_2).
  adj(c3_3, c2_3).
  adj(c3_4, c4_4).
  adj(c3_4, c3_3).
  adj(c3_4, c2_4).
  adj(c3_6, c3_7).
  adj(c3_6, c4_6).
  adj(c3_6, c2_6).
  adj(c3_7, c3_8).
  adj(c3_7, c4_7).
  adj(c3_7, c3_6).
  adj(c3_7, c2_7).
  adj(c3_8, c3_9).
  adj(c3_8, c3_7).
  adj(c3_9, c3_10).
  adj(c3_9, c4_9).
  adj(c3_9, c3_8).
  adj(c3_9, c2_9).
  adj(c3_10, c3_11).
  adj(c3_10, c4_10).
  adj(c3_10, c3_9).
  adj(c3_10, c2_10).
  adj(c3_11, c4_11).
  adj(c3_11, c3_10).
  adj(c3_11, c2_11).
  adj(c4_1, c5_1).
  adj(c4_1, c3_1).
  adj(c4_3, c4_4).
  adj(c4_3, c5_3).
  adj(c4_3, c3_3).
  adj(c4_4, c4_5).
  adj(c4_4, c5_4).
  adj(c4_4, c4_3).
  adj(c4_4, c3_4).
  adj(c4_5, c4_6).
  adj(c4_5, c4_4).
  adj(c4_6, c4_7).
  adj(c4_6, c5_6).
  adj(c4_6, c4_5).
  adj(c4_6, c3_6).
  adj(c4_7, c5_7).
  adj(c4_7, c4_6).
  adj(c4_7, c3_7).
  adj(c4_9, c4_10).
  adj(c4_9, c3_9).
  adj(c4_10, c4_11).
  adj(c4_10, c5_10).
  adj(c4_10, c4_9).
  adj(c4_10, c3_10).
  adj(c4_11, c5_11).
  adj(c4_11, c4_10).
  adj(c4_11, c3_11).
  adj(c5_1, c5_2).
  adj(c5_1, c6_1).
  adj(c5_1, c4_1).
  adj(c5_2, c5_3).
  adj(c5_2, c6_2).
  adj(c5_2, c5_1).
  adj(c5_3, c5_4).
  adj(c5_3, c6_3).
  adj(c5_3, c5_2).
  adj(c5_3, c4_3).
  adj(c5_4, c6_4).
  adj(c5_4, c5_3).
  adj(c5_4, c4_4).
  adj(c5_6, c5_7).
  adj(c5_6, c6_6).
  adj(c5_6, c4_6).
  adj(c5_7, c5_8).
  adj(c5_7, c5_6).
  adj(c5_7, c4_7).
  adj(c5_8, c6_8).
  adj(c5_8, c5_7).
  adj(c5_10, c5_11).
  adj(c5_10, c6_10).
  adj(c5_10, c4_10).
  adj(c5_11, c6_11).
  adj(c5_11, c5_10).
  adj(c5_11, c4_11).
  adj(c6_1, c6_2).
  adj(c6_1, c7_1).
  adj(c6_1, c5_1).
  adj(c6_2, c6_3).
  adj(c6_2, c7_2).
  adj(c6_2, c6_1).
  adj(c6_2, c5_2).
  adj(c6_3, c6_4).
  adj(c6_3, c7_3).
  adj(c6_3, c6_2).
  adj(c6_3, c5_3).
  adj(c6_4, c6_5).
  adj(c6_4, c7_4).
  adj(c6_4, c6_3).
  adj(c6_4, c5_4).
  adj(c6_5, c6_6).
  adj(c6_5, c6_4).
  adj(c6_6, c7_6).
  adj(c6_6, c6_5).
  adj(c6_6, c5_6).
  adj(c6_8, c6_9).
  adj(c6_8, c7_8).
  adj(c6_8, c5_8).
  adj(c6_9, c6_10).
  adj(c6_9, c7_9).
  adj(c6_9, c6_8).
  adj(c6_10, c6_11).
  adj(c6_10, c7_10).
  adj(c6_10, c6_9).
  adj(c6_10, c5_10).
  adj(c6_11, c7_11).
  adj(c6_11, c6_10).
  adj(c6_11, c5_11).
  adj(c7_1, c7_2).
  adj(c7_1, c6_1).
  adj(c7_2, c7_3).
  adj(c7_2, c7_1).
  adj(c7_2, c6_2).
  adj(c7_3, c7_4).
  adj(c7_3, c7_2).
  adj(c7_3, c6_3).
  adj(c7_4, c7_3).
  adj(c7_4, c6_4).
  adj(c7_6, c7_7).
  adj(c7_6, c6_6).
  adj(c7_7, c7_8).
  adj(c7_7, c7_6).
  adj(c7_8, c7_9).
  adj(c7_8, c7_7).
  adj(c7_8, c6_8).
  adj(c7_9, c7_10).
  adj(c7_9, c7_8).
  adj(c7_9, c6_9).
  adj(c7_10, c7_11).
  adj(c7_10, c7_9).
  adj(c7_10, c6_10).
  adj(c7_11, c7_10).
  adj(c7_11, c6_11).

initially
  at(c4_5).
  -visited(c1_1).
  -visited(c1_2).
  -visited(c1_3).
  -visited(c1_4).
  -visited(c1_6).
  -visited(c1_7).
  -visited(c1_8).
  -visited(c1_9).
  -visited(c1_10).
  -visited(c1_11).
  -visited(c2_1).
  -visited(c2_3).
  -visited(c2_4).
  -visited(c2_5).
  -visited(c2_6).
  -visited(c2_7).
  -visited(c2_9).
  -visited(c2_10).
  -visited(c2_11).
  -visited(c3_1).
  -visited(c3_2).
  -visited(c3_3).
  -visited(c3_4).
  -visited(c3_6).
  -visited(c3_7).
  -visited(c3_8).
  -visited(c3_9).
  -visited(c3_10).
  -visited(c3_11).
  -visited(c4_1).
  -visited(c4_3).
  -visited(c4_4).
  visited(c4_5).
  -visited(c4_6).
  -visited(c4_7).
  -visited(c4_9).
  -visited(c4_10).
  -visited(c4_11).
  -visited(c5_1).
  -visited(c5_2).
  -visited(c5_3).
  -visited(c5_4).
  -visited(c5_6).
  -visited(c5_7).
  -visited(c5_8).
  -visited(c5_10).
  -visited(c5_11).
  -visited(c6_1).
  -visited(c6_2).
  -visited(c6_3).
  -visited(c6_4).
  -visited(c6_5).
  -visited(c6_6).
  -visited(c6_8).
  -visited(c6_9).
  -visited(c6_10).
  -visited(c6_11).
  -visited(c7_1).
  -visited(c7_2).
  -visited(c7_3).
  -visited(c7_4).
  -visited(c7_6).
  -visited(c7_7).
  -visited(c7_8).
  -visited(c7_9).
  -visited(c7_10).
  -visited(c7_11).

goal
  visited(c1_1).
  visited(c1_10).
  visited(c3_4).
  visited(c3_6).
  visited(c3_11).
  visited(c4_10).
  visited(c5_1).
  visited(c6_3).
  visited(c6_11).
  visited(c7_1).
  visited(c7_10).
