-- conductors and obstacles of every shape, in a scene turned z up
LIGHTNING(seed_point = POINT{0, 0, 100}, ground = 0, up = VECTOR{0, 0, 1}, metres_per_unit = 5,
  peak_current = 20,
  conductor = MAST{POINT{5, 3, 0}, 20, 0.5}, conductor = SPHERE{POINT{-20, 10, 10}, 4},
  conductor = BOX{POINT{20, 20, 0}, POINT{30, 30, 15}},
  obstacle = BOX{POINT{-10, -10, 30}, POINT{10, 10, 35}}, obstacle = SPHERE{POINT{0, -30, 20}, 6},
  obstacle = MAST{POINT{-5, -5, 0}, 50, 1})
