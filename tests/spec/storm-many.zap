-- flashes past what a storm holds
STORM(duration = 3600, rate = 10)
