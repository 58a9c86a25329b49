LIGHTNING(seed_point = POINT{0, 5, 0}, terrain = "hill.png", terrain_transform = TRANSFORM{scale VECTOR{1, 0, 1}})
