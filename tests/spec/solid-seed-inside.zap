-- the seed point inside an obstacle
LIGHTNING(seed_point = POINT{0, 100, 0}, ground = 0,
  obstacle = SPHERE{POINT{0, 90, 0}, 20})
