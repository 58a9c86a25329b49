// File: default.pov
// Description: the default scene: a bolt by the photographic defaults
//   (default.zap gives only where it starts and ends) out of a cloud base,
//   at night, over hills, a tree and a house. Rendered by `make`.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "zap.inc"
#include "default.inc"
// make prefilters the bolt for this camera (the Makefile's DEFAULT_CAMERA)
#if (Zap_Prefiltered)
  camera { Zap_Camera }
#else
  camera {
    perspective
    location <-380, 10, -1250>
    look_at <-40, 290, 0>
    right x * image_width / image_height
    angle 52
  }
#end
object { Zap_Bolt }
// the rest of the scene, unless the bolt is rendered alone for
// compositing (make FORMAT=exr declares Zap_Bolt_Only): then the
// background is clear, alpha 0, and the bolt's light adds to what it is
// laid over
#if (Zap_Bolt_Only)
background { rgbt <0, 0, 0, 1> }
#else
background { rgb <0.002, 0.003, 0.008> }
Zap_Lights()
// the cloud base: nothing stands between it and the bolt, so its own
// copy of the lights casts no shadow rays (Zap_Shadowless)
light_group {
  #declare Zap_Shadowless = true;
  Zap_Lights()
  #declare Zap_Shadowless = false;
  Zap_Cloud_Base(Zap_Start[0].y - 80, Zap_Start[0], 240, <0.35, 0.35, 0.6>, Zap_Main_Intensity)
  global_lights off
}
#declare Dark = texture {
  pigment { rgb <0.08, 0.09, 0.07> }
  finish { ambient 0 emission 0 diffuse 0.8 }
}
plane { y, Zap_Ground
  texture {
    pigment { rgb <0.10, 0.12, 0.08> }
    normal { bumps 0.4 scale 3 }
    finish { ambient 0 emission 0 diffuse 0.8 }
  }
}
// hills on the horizon
sphere { 0, 1 scale <900, 90, 500> translate <-700, -20, 600> texture { Dark } }
sphere { 0, 1 scale <1200, 60, 700> translate <700, -10, 900> texture { Dark } }
// a tree and a house, 130 and 200 units in front of the camera
union {
  cylinder { 0, y * 6, 0.4 }
  cone { y * 4, 3.5, y * 16, 0 }
  texture { Dark }
  scale 1.4 translate <-362, 0, -1118>
}
union {
  box { <0, 0, 0>, <10, 6, 7> }
  prism { linear_sweep linear_spline 0, 7, 4, <-0.5, 6>, <10.5, 6>, <5, 10>, <-0.5, 6>
    rotate -x * 90 translate z * 7 }
  texture { Dark }
  rotate y * 25 translate <-300, 0, -1050>
}
#end
