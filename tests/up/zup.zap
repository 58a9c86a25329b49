-- yup.zap in a scene whose up is z: its points turned by hand, as
-- POV-Ray's rotate x * 90 turns them ((x, y, z) to (x, -z, y)).
LIGHTNING(
  POINT{0, 0, 3}, 42, 0,
  VECTOR{0.05, 0.05, 0.08}, VECTOR{0.7, 1.0, 0.7}, VECTOR{10, 10, 4},
  COLOUR{0.1, 0.05, 0.07}, 0.5,
  NORMAL{0.279, 0.1}, UNIFORM{0.2, 0.4}, DISC_UNIFORM{2, 4},
  UNIFORM{0.18, 0.75}, UNIFORM{0.45, 0.6}, 0.3,
  max_depth = 2,
  target = POINT{0.5, -0.2, 0},
  up = VECTOR{0, 0, 1},
)
