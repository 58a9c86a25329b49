-- The placement test (tests/run.sh): a bolt 10 units tall, placed by
-- scale 3 translate <5, 0, 2> in tests/place/place.pov.
LIGHTNING(seed_point = POINT{0, 10, 0}, seed = 4, ground = 0)
