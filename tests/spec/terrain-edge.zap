LIGHTNING(seed_point = POINT{0, 5, 0}, terrain = "hill.png", target = POINT{3, 0, 0})
