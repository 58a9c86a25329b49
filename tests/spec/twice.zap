LIGHTNING(POINT{0, 10, 0},
  seed_point = POINT{0, 20, 0})
