LIGHTNING(seed_point = POINT{0, 1e300, 0}, ground = -1e300)
