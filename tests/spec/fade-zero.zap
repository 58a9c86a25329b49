LIGHTNING(fade_distance = 0)
