-- a cloud top given to a kind that has no cloud of its own
LIGHTNING(type = cloud_to_cloud, seed_point = POINT{0, 50, 0}, ground = 0,
  cloud_top = 80)
