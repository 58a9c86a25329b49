// File: figure7.pov
// Description: Figure 7 of the paper: two spherical implicit surfaces
//   blending (figure7.soft), glowing from their field (eq. (5)-(6)) out to
//   its zero contour. `make figure7` renders it.
#version 3.7;
#declare Eye = <0, 1.2, -9>;
#declare Zap_Glow_Camera = Eye;  // the glow is drawn for this camera
#include "figure7.inc"
global_settings { assumed_gamma 1.0 max_trace_level Figure7_Trace_Level }
camera { location Eye look_at <0, 0, 0> right x * image_width / image_height angle 40 }
background { rgb 0 }
light_source { <-6, 8, -10> rgb 0.8 }
Figure7_Struck(texture { pigment { rgb <0.35, 0.4, 0.5> } finish { ambient 0 emission 0 diffuse 0.7 specular 0.3 roughness 0.02 } })
