-- a cloud whose base is under the ground
LIGHTNING(type = intracloud, seed_point = POINT{0, 50, 0}, ground = 0,
  cloud_base = -10)
