-- a listed flash after the storm is over
STORM(duration = 5, flash = 1, flash = 6)
