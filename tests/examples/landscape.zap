-- A bolt for Debian's povray-examples advanced/landscape.pov (tests/run.sh):
-- that scene is z up, so this spec says so and gives the scene's points.
LIGHTNING(
  seed_point = POINT{-0.6, -0.9, 1.1},
  seed = 3,
  ground = 0.05,
  up = VECTOR{0, 0, 1},
)
