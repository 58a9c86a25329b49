-- Figure 6: the Figure 4 bolt aimed at the roof of the coach of
-- scenes/coach.soft (scenes/figure6.pov); every other field is Figure 4's,
-- the paper's model (style = paper). The coach is 23 m long at 1.25 m a
-- unit: the thunder of a strike 32 m away.
LIGHTNING(
  target = POINT{835, 1059.3, 3800},
  style = paper,
  metres_per_unit = 1.25,
)
