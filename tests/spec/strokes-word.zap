LIGHTNING(return_strokes = sine)
