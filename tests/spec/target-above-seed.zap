LIGHTNING(POINT{0, 10, 0}, 1, 0, target = POINT{0, 12, 0})
