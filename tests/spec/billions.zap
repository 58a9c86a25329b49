LIGHTNING(max_segments = 1e12)
