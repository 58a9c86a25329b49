// File: tiny.pov
// Description: the animation test's scene (tests/run.sh): a frame of
//   tiny.zap's bolt over a white plane it lights, seen from the front.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "zap.inc"
Zap_Include("tiny")
// the test's prefiltered frames are made for this camera (ANIM_CAMERA)
#if (Zap_Prefiltered)
  camera { Zap_Camera }
#else
  camera { location <0, 1.5, -8> look_at <0, 1.2, 0> angle 40 }
#end
background { rgb 0 }
object { Zap_Bolt }
Zap_Lights()
plane { y, 0 pigment { rgb 1 } finish { ambient 0 emission 0 diffuse 1 } }
