LIGHTNING(seed_point = POINT{0, 5, 0}, terrain = "hill.png", terrain_transform = TRANSFORM{spin VECTOR{0, 1, 0}})
