-- The Figure 4 bolt aimed at the top of a 12-unit pole standing at
-- (838, 1055, 3800) (scenes/strike.pov): every field is Figure 4's but the
-- target, so the main channel ends on the pole while the branches still
-- stop at the ground; the paper's model (style = paper). A metre a unit:
-- a 12 m pole, its thunder heard 45 m away.
LIGHTNING(
  target = POINT{838, 1067, 3800},
  style = paper,
  metres_per_unit = 1,
)
