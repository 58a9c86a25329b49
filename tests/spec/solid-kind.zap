-- an upward bolt among obstacles
LIGHTNING(seed_point = POINT{0, 100, 0}, ground = 0, type = intracloud,
  obstacle = SPHERE{POINT{30, 30, 0}, 5})
