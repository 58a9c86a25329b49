-- a shape zap does not know
LIGHTNING(seed_point = POINT{0, 100, 0}, ground = 0,
  obstacle = CONE{POINT{5, 0, 0}, 20, 1})
