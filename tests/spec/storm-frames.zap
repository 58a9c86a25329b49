-- a storm shorter than a frame
STORM(duration = 0.01, fps = 10)
