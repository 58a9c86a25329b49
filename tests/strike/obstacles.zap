-- make test's obstacles: a box right under the seed point, so that the
-- straight way down runs through it, a ball and a mast beside the way,
-- and a model's primitives (haystack.soft) above the box and beside it
LIGHTNING(seed_point = POINT{0, 100, 0}, ground = 0,
  obstacle = BOX{POINT{-8, 40, -8}, POINT{8, 50, 8}},
  obstacle = SPHERE{POINT{15, 25, 0}, 6},
  obstacle = MAST{POINT{-12, 0, 5}, 60, 1},
  obstacle = MODEL{"haystack.soft"})
