-- an upward bolt aimed below where it starts
LIGHTNING(type = ground_to_cloud, seed_point = POINT{0, 20, 0}, ground = 0,
  target = POINT{0, 10, 0})
