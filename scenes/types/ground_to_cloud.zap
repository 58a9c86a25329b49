-- make types (scenes/types.pov): upward lightning from the top of a
-- 16-unit mast into the cloud base at 100.
LIGHTNING(
  type = ground_to_cloud,
  seed_point = POINT{0, 16, 0},
  seed = 3,
  ground = 0,
  target = POINT{10, 100, 0},
)
