-- A bolt for Debian's povray-examples interior/fog_std.pov (tests/run.sh):
-- left of the red sphere, 140 units into that scene's fog.
LIGHTNING(
  seed_point = POINT{-75, 100, 40},
  seed = 5,
  ground = -10,
)
