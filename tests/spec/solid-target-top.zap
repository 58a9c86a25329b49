-- a target on a conductor's top wins over the conductor beside it, the
-- leader steering round the ball in its straight way (Strike points)
LIGHTNING(seed_point = POINT{0, 100, 0}, ground = 0, target = POINT{5, 20, 0},
  conductor = MAST{POINT{5, 0, 0}, 20, 0.5}, conductor = MAST{POINT{-5, 0, 0}, 40, 0.5},
  obstacle = SPHERE{POINT{3, 60, 0}, 6})
