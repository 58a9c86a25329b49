LIGHTNING(glow_width = inf)
