-- a storm with no flashes to draw
STORM(rate = 0)
