-- @NAME@'s bolt, made by `zap new` (zap --help lists every field). Only
-- where it starts and where the ground is: every other field is sized to
-- the drop between them (the photographic style), so the same two lines
-- make a bolt of this look at any scale. Set a field to change one thing,
-- e.g. seed = 7 for another bolt, target = POINT{x, 0, z} to aim it, or
-- frames = 60 for a longer animation (then Final_Frame in @NAME@.ini too).
LIGHTNING(
  seed_point = POINT{0, 400, 0},
  seed = 1,
  ground = 0,
)
