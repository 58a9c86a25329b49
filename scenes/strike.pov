// File: strike.pov
// Description: the bolt of strike.zap hits a pole; the flash lights the pole
//   from above and the shed beside it casts a shadow across the ground.
//   `make strike` renders it.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare Zap_Glow_Color = rgb <0.006, 0.01, 0.03>;
#ifndef (Flash) #declare Flash = 1; #end
#include "zap.inc"
Zap_Include("strike")  // strike.inc, or frame Zap_Frame's strike-NNN.inc
#declare Zap_Light_Color = Zap_Light_Color * Flash;
#declare Base = <Zap_Target.x, Zap_Ground, Zap_Target.z>;
#declare Height = Zap_Target.y - Zap_Ground;
// make strike prefilters the bolt for this camera (the Makefile's
// STRIKE_CAMERA), as its animation's frames are
#if (Zap_Prefiltered)
  camera { Zap_Camera }
#else
  camera {
    perspective
    location Base + <14, 5, -42>
    look_at Base + <-6, Height * 0.6, 0>
    right x * image_width / image_height
    angle 50
  }
#end
background { rgb <0.003, 0.004, 0.008> }
object { Zap_Bolt }
Zap_Lights()
#declare Wood = texture {
  pigment { rgb <0.35, 0.25, 0.17> }
  finish { ambient 0 emission 0 diffuse 0.8 }
}
// the pole, a little short of the target so the channel meets its top
union {
  cylinder { Base, Base + y * (Height - 0.05), 0.22 }
  box { <-1.6, -0.12, -0.12>, <1.6, 0.12, 0.12> translate Base + y * (Height - 1.2) }
  texture { Wood }
}
// a shed beside the pole
union {
  box { <0, 0, 0>, <6, 3.2, 5> }
  prism { linear_sweep linear_spline 0, 5, 4, <-0.3, 3.2>, <6.3, 3.2>, <3, 5.2>, <-0.3, 3.2>
    rotate -x * 90 translate z * 5 }
  texture { pigment { rgb <0.5, 0.5, 0.52> } finish { ambient 0 emission 0 diffuse 0.8 } }
  translate Base + <-16, 0, 0>
}
// the ground
plane { y, Zap_Ground
  pigment { rgb <0.12, 0.14, 0.08> }
  normal { bumps 0.3 scale 0.5 }
  finish { ambient 0 emission 0 diffuse 0.8 }
}
