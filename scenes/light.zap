LIGHTNING(
  -- seed point
  POINT{830.0,1150.0,3800.0},
  -- random number generator seed
  2,
  -- ground elevation,
  1055.0,
  -- initial value for w parameter
  VECTOR{0.4, 0.4, 0.64},
  -- value for m parameter
  VECTOR{0.7, 1.0, 0.7},
  -- value for n parameter
  VECTOR{10.0, 10.0, 4.0},
  -- colour of glow
  COLOUR{0.1, 0.05, 0.07},
  -- width of glow
  3.84,
  -- angle (in radians) and std. deviation
  -- for tortuosity (twist) of channel
  NORMAL{0.179, 0.1},
  -- length of each segment; uniform
  -- distribution
  UNIFORM{0.1, 0.25},
  -- number of branch segments; discrete
  -- uniform distribution
  DISC_UNIFORM{10,20},
  -- angle of branches wrt
  -- parent segment;
  UNIFORM{0.18, 0.75},
  -- width of branch relative
  -- to parent
  UNIFORM{0.45, 0.6},
  -- branch probability
  0.025,
  -- not the paper's: the scale, for the thunder of make anim SCENE=figure8
  -- (a 950 m bolt heard 2 km away)
  metres_per_unit = 10,
)
