LIGHTNING(seed_point = POINT{0, 5, 0}, ground = 0, terrain_transform = TRANSFORM{scale VECTOR{2, 2, 2}})
