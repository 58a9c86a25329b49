// File: default.pov
// Description: the default scene: the paper's Figure 4 bolt (light.zap), shaded,
//   framed from its bounding box. Rendered by `make`.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "light.inc"
background { rgb 0 }
Zap_Frame_Camera(Zap_Min, Zap_Max, image_width / image_height, 0.06)
object { Zap_Bolt }
