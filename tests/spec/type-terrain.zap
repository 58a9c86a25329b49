-- a terrain is the ground a cloud-to-ground bolt strikes
LIGHTNING(type = cloud_to_cloud, terrain = "hill.png")
