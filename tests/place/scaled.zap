-- tests/place/unit.zap written at the placement's scale and place.
LIGHTNING(seed_point = POINT{5, 30, 2}, seed = 4, ground = 0)
