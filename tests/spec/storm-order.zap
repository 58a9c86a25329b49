-- listed flashes out of order
STORM(duration = 5, flash = 2.5, flash = 1)
