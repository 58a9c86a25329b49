-- a flat leader falls into the crevice between two balls
LIGHTNING(seed_point = POINT{0, 100, 0}, ground = 0, flat = 1, seed = 1,
  obstacle = SPHERE{POINT{-10, 40, 0}, 10}, obstacle = SPHERE{POINT{10, 40, 0}, 10})
