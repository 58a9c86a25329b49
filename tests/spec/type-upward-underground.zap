-- an upward bolt starting below the ground
LIGHTNING(type = ground_to_cloud, seed_point = POINT{0, -5, 0}, ground = 0)
