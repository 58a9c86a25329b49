LIGHTNING(
  POINT{0, 50, 0}, 3, 0,
  target = POINT{5, 2, 1},
  branching = controlled,
  max_depth = 2, branch_growth = 0.5, frames = 12, fps = 24, lights = 4
)
