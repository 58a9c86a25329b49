-- a negative flash rate
STORM(duration = 5, rate = -2)
