// File: up.pov
// Description: the up test (tests/run.sh): bolt.inc's bolt, its lights,
//   a ground and a ball they light, seen from the front. With Turn=1 the
//   camera and the objects are turned by rotate x * 90, the scene of a
//   z-up world; zap turns a bolt with up = z the same way itself.
//   Frame=1: the camera is Zap_Frame_Camera_Up's; 2: the include's
//   Zap_Camera, from zap bolt --frame-view.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "zap.inc"
#include "bolt.inc"
#ifndef (Turn) #declare Turn = 0; #end
#ifndef (Frame) #declare Frame = 0; #end

#if (Frame = 2)
  camera { Zap_Camera }
#elseif (Frame)
  Zap_Frame_Camera_Up(Zap_Min, Zap_Max, Zap_Up, image_width / image_height, 0.06)
#else
  camera {
    location vrotate(<0.3, 1.2, -7>, x * 90 * Turn)
    look_at vrotate(<0.2, 1.3, 0>, x * 90 * Turn)
    sky vrotate(y, x * 90 * Turn)
    right vrotate(x, x * 90 * Turn) * image_width / image_height
    up vrotate(y, x * 90 * Turn)
    angle 40
  }
#end
background { rgb 0 }
object { Zap_Bolt }
Zap_Lights()
plane { Zap_Up, Zap_Ground pigment { rgb 1 } finish { ambient 0 emission 0 diffuse 1 } }
sphere { <0.9, 0.4, -0.5>, 0.4 rotate x * 90 * Turn pigment { rgb <1, 0.8, 0.6> } finish { ambient 0 emission 0 diffuse 1 } }
