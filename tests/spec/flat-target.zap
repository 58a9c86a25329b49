LIGHTNING(flat = 1, target = POINT{830, 1055, 3900})
