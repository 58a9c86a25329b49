// File: light-group.pov
// Description: a bolt's lights in a light group (bolt.inc, any bolt). A
//   2 x 1 image, seen straight down onto two white squares on the ground:
//   the left one is in Zap_Light_Group and lit, the right one is outside it
//   and stays black; with Declare=Bolt=1 the bolt's own media and skeleton
//   stand over both (no_image) and must cast no shadow.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "bolt.inc"
#ifndef (Bolt) #declare Bolt = 0; #end
#declare C = (Zap_Min + Zap_Max) / 2;
#declare Half = max(Zap_Max.x - Zap_Min.x, Zap_Max.z - Zap_Min.z) + 1;
camera {
  orthographic
  location <C.x, Zap_Ground + 1e-3, C.z>
  direction -y
  right x * 4 * Half
  up z * 2 * Half
}
#declare Square = box { <-Half, -1, -Half>, <Half, 0, Half>
  pigment { rgb 1 }
  finish { ambient 0 emission 0 diffuse 1 specular 0 }
}
Zap_Light_Group(object { Square translate <C.x - Half, Zap_Ground, C.z> }, off)
object { Square translate <C.x + Half, Zap_Ground, C.z> }
#if (Bolt)
  object { Zap_Bolt no_image }
  object { Zap_Skeleton() no_image }
#end
