-- A bolt for Debian's povray-examples advanced/sunsethf.pov (tests/run.sh):
-- onto the island peak at (14.7, 36, 53.8) of that scene's height_field,
-- read from the same PNG through the same five steps of its transform;
-- the sea at y = -10 is the ground.
LIGHTNING(
  seed_point = POINT{40, 300, 120},
  seed = 7,
  ground = -10,
  target = POINT{14.74, 0, 53.8},
  terrain = "/usr/share/povray-3.7/include/fract003.png",
  terrain_transform = TRANSFORM{scale VECTOR{320, 256, 200}, scale VECTOR{2, 0.5, 2},
      translate VECTOR{-160, -63.5, -100}, rotate VECTOR{0, 10, 0}, translate VECTOR{-80, 0, -30}},
)
