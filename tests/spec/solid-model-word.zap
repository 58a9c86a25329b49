-- a model without quotes round its file name
LIGHTNING(seed_point = POINT{0, 100, 0}, ground = 0,
  obstacle = MODEL{haystack})
