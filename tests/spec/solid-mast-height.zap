-- a mast of negative height
LIGHTNING(seed_point = POINT{0, 100, 0}, ground = 0, metres_per_unit = 10,
  conductor = MAST{POINT{5, 0, 0}, -20, 0.5})
