-- make bench's landscape's second bolt (tests/bench/landscape.pov,
-- Bolts=2): Figure 4's bolt under another seed, striking the ground
-- behind the house.
LIGHTNING(
  POINT{800, 1150, 3830}, 5, 1055.0,
  target = POINT{806, 1055, 3830},
)
