LIGHTNING(seed = 2.5)
