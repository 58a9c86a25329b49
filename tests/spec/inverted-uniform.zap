LIGHTNING(
  segment_length = UNIFORM{0.25, 0.1})
