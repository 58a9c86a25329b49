LIGHTNING(glow_width = 1e-999)
