-- up must have a direction
LIGHTNING(up = VECTOR{0, 0, 0})
