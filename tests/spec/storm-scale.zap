-- a storm whose scale is 0
STORM(metres_per_unit = 0)
