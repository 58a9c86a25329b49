-- a leaning haystack (a model's ellipsoid) to go round
LIGHTNING(seed_point = POINT{0, 100, 0}, ground = 0,
  obstacle = MODEL{"../strike/haystack.soft"})
