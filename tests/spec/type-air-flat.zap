-- a flat cloud-to-air bolt, its default target
LIGHTNING(type = cloud_to_air, seed_point = POINT{0, 50, 0}, ground = 0, flat = 1)
