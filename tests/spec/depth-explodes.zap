LIGHTNING(branch_probability = 1, branch_growth = 0, max_depth = 16,
          max_segments = 20000)
