LIGHTNING(seed = 3; ground = 1)
