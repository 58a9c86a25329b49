-- a box with no depth
LIGHTNING(seed_point = POINT{0, 100, 0}, ground = 0,
  obstacle = BOX{POINT{-5, 0, 1}, POINT{5, 10, 1}})
