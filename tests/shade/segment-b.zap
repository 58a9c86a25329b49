-- One straight vertical segment from y = 1 to the ground at y = 0, a
-- different n in each channel (4, 2, 10) and a narrow glow: the shading
-- tests compare its profile with eq. (1) + eq. (3).
LIGHTNING(
  POINT{0, 1, 0}, 1, 0,
  VECTOR{0.1, 0.1, 0.1}, VECTOR{1, 0.8, 0.6}, VECTOR{4, 2, 10},
  COLOUR{0.2, 0.3, 0.4}, 0.15,
  NORMAL{0, 0}, UNIFORM{2, 2}, DISC_UNIFORM{1, 1},
  UNIFORM{0.2, 0.3}, UNIFORM{0.5, 0.5}, 0,
)
