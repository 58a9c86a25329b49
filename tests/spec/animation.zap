-- Every animation and light field named, for the spec cases.
LIGHTNING(
  frames = 48, fps = 24, leader_frames = 12, leader_brightness = 0.3,
  return_strokes = strokes, strokes = 3, stroke_interval = 0.05,
  slow_motion = 3, later_strokes = 0.6,
  lights = 0, fade_distance = 20, light_colour = COLOUR{1, 1, 1},
)
