-- The default scene's bolt (scenes/default.pov): where it starts and ends,
-- nothing else, so every other field is sized to its 640-unit drop
-- (style = photo; README, "The look"); and the scene's scale, 2 m a
-- unit, a drop of 1.3 km, for its thunder (README, "Thunder").
LIGHTNING(
  seed_point = POINT{0, 640, 0},
  seed = 3,
  ground = 0,
  metres_per_unit = 2,
)
