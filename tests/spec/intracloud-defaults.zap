-- an intracloud flash, its target and cloud the defaults
LIGHTNING(type = intracloud, seed_point = POINT{0, 50, 0}, ground = 0)
