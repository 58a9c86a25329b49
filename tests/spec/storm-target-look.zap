-- the look spec of storm-target.zap: a target among obstacles, valid
-- alone (the leader steers to it)
LIGHTNING(seed_point = POINT{100, 150, 400}, ground = 0, target = POINT{100, 0, 400},
  obstacle = BOX{POINT{-300, 20, 250}, POINT{-250, 30, 260}})
