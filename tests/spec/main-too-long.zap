LIGHTNING(max_segments = 400)
