-- a flash that starts above its own cloud
LIGHTNING(type = intracloud, seed_point = POINT{0, 50, 0}, ground = 0,
  target = POINT{60, 48, 0}, cloud_top = 49)
