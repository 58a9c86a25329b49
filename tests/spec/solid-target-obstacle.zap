-- a target on an obstacle's top: only a conductor can be struck
LIGHTNING(seed_point = POINT{0, 100, 0}, ground = 0, target = POINT{0, 10, 0},
  obstacle = BOX{POINT{-5, 0, -5}, POINT{5, 10, 5}})
