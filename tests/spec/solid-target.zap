-- a target inside a conductor: the channel could not reach it
LIGHTNING(seed_point = POINT{0, 100, 0}, ground = 0, target = POINT{5, 10, 0},
  metres_per_unit = 10, conductor = MAST{POINT{5, 0, 0}, 20, 0.5})
