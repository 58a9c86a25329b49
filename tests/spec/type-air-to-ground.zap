-- a bolt that ends in the air, aimed at the ground
LIGHTNING(type = cloud_to_air, seed_point = POINT{0, 100, 0}, ground = 0,
  target = POINT{30, 0, 0})
