// File: figure4.pov
// Description: the paper's Figure 4 bolt (light.zap), shaded,
//   framed from its bounding box. Rendered by `make figure4`.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "light.inc"
background { rgb 0 }
// make prefilters the bolt for this camera at the size it renders
// (README, "Fast renders"); a bolt drawn for any view gets the same frame.
#if (Zap_Prefiltered)
  camera { Zap_Camera }
#else
  Zap_Frame_Camera(Zap_Min, Zap_Max, image_width / image_height, 0.06)
#end
object { Zap_Bolt }
