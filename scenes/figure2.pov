// File: figure2.pov
// Description: one panel of Figure 2: the skeleton of light.zap under the
//   seed whose include is first on the library path (make figure2).
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "light.inc"
background { rgb 0 }
Zap_Frame_Camera(Zap_Min, Zap_Max, image_width / image_height, 0.04)
object { Zap_Skeleton() }
