LIGHTNING(
  segment_lenght = UNIFORM{0.4, 1.6},
)
