-- cloud to cloud from a point to itself
LIGHTNING(type = cloud_to_cloud, seed_point = POINT{0, 100, 0}, ground = 0,
  target = POINT{0, 100, 0})
