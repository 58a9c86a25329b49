-- One straight segment from (0, 5, 0) to the ground at (3, 0, 0): the
-- line-light known answer integrates POV-Ray's attenuation along it.
LIGHTNING(
  POINT{0, 5, 0}, 1, 0,
  VECTOR{0.1, 0.1, 0.1}, VECTOR{1, 1, 1}, VECTOR{10, 10, 10},
  COLOUR{0.1, 0.1, 0.1}, 0.5,
  NORMAL{0, 0}, UNIFORM{10, 10}, DISC_UNIFORM{1, 1},
  UNIFORM{0.2, 0.3}, UNIFORM{0.5, 0.5}, 0,
  target = POINT{3, 0, 0},
  fade_distance = 2,
  light_colour = COLOUR{1, 1, 1},
)
