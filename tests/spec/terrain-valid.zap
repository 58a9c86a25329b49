LIGHTNING(seed_point = POINT{0, 5, 0}, seed = 3, ground = -1,
  terrain = "hill.png", terrain_transform = TRANSFORM{scale VECTOR{4, 2, 4}, translate VECTOR{-2, 0, -2}},
  target = POINT{0.5, 0, 0.5})
