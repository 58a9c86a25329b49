-- A channel of two segments bent by 30 degrees in the plane z = 0 (the
-- second clipped by the ground): the shading tests compare the joint
-- with the reference renderer.
LIGHTNING(
  POINT{0, 1.6, 0}, 1, 0,
  VECTOR{0.1, 0.1, 0.16}, VECTOR{0.7, 1.0, 0.7}, VECTOR{10, 10, 4},
  COLOUR{0.1, 0.05, 0.07}, 0.3,
  NORMAL{0.5235987755982988, 0}, UNIFORM{1, 1}, DISC_UNIFORM{1, 1},
  UNIFORM{0.2, 0.3}, UNIFORM{0.5, 0.5}, 0,
  flat = 1,
)
