-- a field storms do not have
STORM(duration = 5, strokes = 3)
