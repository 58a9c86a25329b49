-- a box upside down
STORM(box_min = POINT{0, 100, 0}, box_max = POINT{100, 0, 100})
