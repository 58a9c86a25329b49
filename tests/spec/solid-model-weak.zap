-- a model none of whose primitives has a surface of its own
LIGHTNING(seed_point = POINT{0, 100, 0}, ground = 0,
  obstacle = MODEL{"solid-weak.soft"})
