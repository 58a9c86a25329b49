-- a comment before
LIGHTNING(POINT{1,2e1,3}, 7, -1.5e0) -- and after
