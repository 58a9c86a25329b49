LIGHTNING(branch_probability = 1.5)
