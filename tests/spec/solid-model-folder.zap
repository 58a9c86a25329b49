-- a model that is a folder
LIGHTNING(seed_point = POINT{0, 100, 0}, ground = 0,
  obstacle = MODEL{"."})
