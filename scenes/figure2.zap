-- Figure 2: the paper's Figure 4 values with segments ten times as long,
-- so that at contact-sheet size the channel's turns and the branches read;
-- the seed comes from the command line (make figure2 renders seeds 1-8).
LIGHTNING(
  POINT{0, 100, 0}, 1, 0,
  VECTOR{0.4, 0.4, 0.64}, VECTOR{0.7, 1.0, 0.7}, VECTOR{10.0, 10.0, 4.0},
  COLOUR{0.1, 0.05, 0.07}, 3.84,
  NORMAL{0.279, 0.1},
  UNIFORM{1.0, 2.5},
  DISC_UNIFORM{10, 20},
  UNIFORM{0.18, 0.75},
  UNIFORM{0.45, 0.6},
  0.04,
)
