-- every kind weighed 0
STORM(cloud_to_ground = 0, cloud_to_cloud = 0, cloud_to_air = 0)
