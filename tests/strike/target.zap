-- make test's target among obstacles: obstacles.zap's solids, a target
-- right under the seed point (the straight way runs through the box), and
-- a mast conductor beside it that would draw the leader without one
LIGHTNING(seed_point = POINT{0, 100, 0}, ground = 0, target = POINT{0, 0, 0},
  obstacle = BOX{POINT{-8, 40, -8}, POINT{8, 50, 8}},
  obstacle = SPHERE{POINT{15, 25, 0}, 6},
  obstacle = MAST{POINT{-12, 0, 5}, 60, 1},
  obstacle = MODEL{"haystack.soft"},
  conductor = MAST{POINT{6, 0, -4}, 30, 0.5})
