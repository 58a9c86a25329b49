-- A bolt onto POV-Ray's fract003.png terrain (tests/terrain/check.pov
-- gives POV-Ray the same height_field): a 640 x 400 landscape 128 high,
-- turned 10 degrees; the plane 100 below it is the ground beyond its edge.
LIGHTNING(
  seed_point = POINT{0, 160, 0},
  seed = 1,
  ground = -100,
  terrain = "fract003.png",
  terrain_transform = TRANSFORM{scale VECTOR{640, 128, 400}, translate VECTOR{-320, -40, -200},
                                rotate VECTOR{0, 10, 0}},
)
