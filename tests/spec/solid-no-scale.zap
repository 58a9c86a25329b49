-- a conductor, and no scale for the striking distance
LIGHTNING(seed_point = POINT{0, 100, 0}, ground = 0,
  obstacle = SPHERE{POINT{30, 30, 0}, 5},
  conductor = MAST{POINT{5, 0, 0}, 20, 0.5})
