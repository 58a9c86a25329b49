-- make types (scenes/types.pov): a flash inside the cloud, above its base
-- at 96: what is seen is the cloud lit from within.
LIGHTNING(
  type = intracloud,
  seed_point = POINT{-55, 104, 0},
  seed = 3,
  ground = 0,
  target = POINT{55, 110, 0},
  cloud_base = 97,
  cloud_top = 130,
)
