LIGHTNING(segment_length = UNIFORM{0, 0.1})
