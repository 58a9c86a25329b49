-- a target in a cage of obstacles whose gaps no step fits through: the
-- leader slides off the roof to the ground
LIGHTNING(seed_point = POINT{0, 100, 0}, ground = 0, target = POINT{0, 0, 0},
  obstacle = BOX{POINT{-1.5, 2, -1.5}, POINT{1.5, 2.5, 1.5}},
  obstacle = BOX{POINT{-1.5, 0, -1.5}, POINT{-1.2, 1.9, 1.5}},
  obstacle = BOX{POINT{1.2, 0, -1.5}, POINT{1.5, 1.9, 1.5}},
  obstacle = BOX{POINT{-1.1, 0, -1.5}, POINT{1.1, 1.9, -1.2}},
  obstacle = BOX{POINT{-1.1, 0, 1.2}, POINT{1.1, 1.9, 1.5}})
