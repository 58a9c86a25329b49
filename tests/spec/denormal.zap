LIGHTNING(glow_width = 4.9e-324)
