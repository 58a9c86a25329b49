-- three listed flashes, one a storm's look spec beside it
STORM(duration = 3, flash = 0.2, flash = 1.1, flash = 2, spec = "defaults.zap")
