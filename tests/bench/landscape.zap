-- make bench's landscape (tests/bench/landscape.pov): the Figure 4 bolt
-- aimed at the top of a tree standing at (838, 1055, 3800).
LIGHTNING(
  target = POINT{838, 1065.5, 3800},
)
