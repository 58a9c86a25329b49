-- make rods (scenes/rods.pov): a small town under a cloud 1 km up (10 m
-- a unit): two lightning rods of different heights, a tree and two
-- houses, all conductors; the leader finds its own strike point.
LIGHTNING(seed_point = POINT{0, 100, 0}, ground = 0, metres_per_unit = 10,
  conductor = MAST{POINT{-14, 0, 0}, 14, 0.25},      -- the church's rod
  conductor = MAST{POINT{13, 0, 4}, 8, 0.25},        -- the barn's rod
  conductor = MODEL{"tree.soft"},                    -- the tree's crown
  conductor = MAST{POINT{1, 0, 8}, 5, 0.4},          -- its trunk
  conductor = BOX{POINT{-17, 0, -3}, POINT{-11, 8, 3}},  -- the church
  conductor = BOX{POINT{9, 0, 0}, POINT{17, 5, 8}},  -- the barn
)
