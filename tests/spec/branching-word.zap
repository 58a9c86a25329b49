LIGHTNING(branching = sometimes)
