LIGHTNING(seed = 9, ground = 1000, w = VECTOR{0.2, 0.2, 0.3}, glow_colour = COLOR{0.1, 0.1, 0.2})
