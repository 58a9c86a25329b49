LIGHTNING(
  segment_length UNIFORM{0.4, 1.6},
)
