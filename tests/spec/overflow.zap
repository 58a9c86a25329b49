LIGHTNING(glow_width = 1e999)
