// Two generated bolts in one scene must not collide: each has its prefix.
#version 3.7;
#include "left.inc"
#include "right.inc"
#if (Left_Seed = Right_Seed) #error "the two bolts share a seed" #end
#debug concat("two bolts: 2 ", str(Left_Count, 0, 0), " ", str(Right_Count, 0, 0), "\n")
camera { orthographic location <0, 1.5, -10> look_at <0, 1.5, 0> right x * 4 up y * 3 }
object { Left_Skeleton() translate -x }
object { Right_Skeleton() translate x }
