-- a look spec that cannot grow
STORM(duration = 2, flash = 1, spec = "billions.zap")
