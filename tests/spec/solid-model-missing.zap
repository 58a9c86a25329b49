-- a model that is not there
LIGHTNING(seed_point = POINT{0, 100, 0}, ground = 0,
  obstacle = MODEL{"no-such.soft"})
