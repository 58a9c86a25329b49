-- a target and a conductor: which wins is unclear
LIGHTNING(seed_point = POINT{0, 100, 0}, ground = 0, target = POINT{10, 0, 0},
  metres_per_unit = 10, conductor = MAST{POINT{5, 0, 0}, 20, 0.5})
