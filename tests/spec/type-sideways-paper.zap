-- cloud to cloud, the paper's values otherwise
LIGHTNING(type = cloud_to_cloud, style = paper, target = POINT{900, 1140, 3810})
