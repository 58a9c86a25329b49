-- @NAME@'s bolt, made by `zap new` (zap --help lists every field). Only
-- where it starts and where the ground is: every other field is sized to
-- the drop between them (the photographic style), so the same two lines
-- make a bolt of this look at any scale. Set a field to change one thing,
-- e.g. seed = 7 for another bolt, target = POINT{x, 0, z} to aim it, or
-- frames = 60 for a longer animation (then Final_Frame in @NAME@.ini too).
-- metres_per_unit times the thunder in make anim's MP4: at 2, an 800 m
-- bolt heard 1.6 km away.
LIGHTNING(
  seed_point = POINT{0, 400, 0},
  seed = 1,
  ground = 0,
  metres_per_unit = 2,
)
