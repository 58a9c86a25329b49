LIGHTNING(max_segments = 100)
