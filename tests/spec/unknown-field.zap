LIGHTNING(colour = COLOUR{1, 1, 1})
