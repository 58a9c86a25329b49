-- a field given twice
STORM(seed = 3, duration = 4, seed = 5)
