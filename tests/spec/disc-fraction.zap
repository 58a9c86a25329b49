LIGHTNING(branch_segments = DISC_UNIFORM{10.5, 20})
