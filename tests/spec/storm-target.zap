-- a storm whose look spec has a target among solids: a storm's
-- cloud-to-ground flashes each find their own strike point
STORM(duration = 3, spec = "storm-target-look.zap", flash = 0.5, cloud_to_ground = 1)
