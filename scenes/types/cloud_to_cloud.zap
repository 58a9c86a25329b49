-- make types (scenes/types.pov): a flash running sideways under the cloud
-- base, from one cell of the storm to another.
LIGHTNING(
  type = cloud_to_cloud,
  seed_point = POINT{-60, 92, 0},
  seed = 3,
  ground = 0,
  target = POINT{60, 88, 0},
)
