LIGHTNING(frames = 10, leader_frames = 12)
