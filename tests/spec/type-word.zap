-- a kind zap does not know
LIGHTNING(type = sheet)
