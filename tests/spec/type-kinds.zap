-- an upward flash from a mast in a z-up scene
LIGHTNING(type = ground_to_cloud, seed_point = POINT{0, 0, 12}, ground = 0,
  target = POINT{4, 0, 90}, up = VECTOR{0, 0, 1})
