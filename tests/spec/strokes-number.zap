LIGHTNING(return_strokes = 3)
