-- a model with a mistake in it: its own file:line:col
LIGHTNING(seed_point = POINT{0, 100, 0}, ground = 0,
  conductor = MODEL{"solid-bad.soft"}, metres_per_unit = 1)
