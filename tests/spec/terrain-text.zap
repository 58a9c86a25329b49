LIGHTNING(seed_point = POINT{0, 5, 0}, terrain = "terrain-text.zap")
