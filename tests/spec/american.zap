-- the American spelling of the colour fields, as COLOR{} is accepted
LIGHTNING(glow_color = COLOR{0.01, 0.005, 0.007}, light_color = COLOR{1, 1, 1})
