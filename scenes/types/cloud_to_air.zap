-- make types (scenes/types.pov): a bolt out of the cloud base that ends
-- in the air, thinning and dimming to its tip.
LIGHTNING(
  type = cloud_to_air,
  seed_point = POINT{-30, 100, 0},
  seed = 3,
  ground = 0,
  target = POINT{20, 40, 0},
)
