-- make types (scenes/types.pov): a cloud-to-ground bolt out of the cloud
-- base at 100 to the ground at 0, the photographic defaults for the rest.
LIGHTNING(seed_point = POINT{-20, 100, 0}, seed = 3, ground = 0)
