// File: negative.pov
// Description: the paper's caveat: a negative primitive (negative.soft)
//   bites into a sphere and pulls the glow's zero contour in with it, so the
//   glow thins over the bite. `make negative` renders it.
#version 3.7;
#declare Eye = <0, 1.2, -9>;
#declare Zap_Glow_Camera = Eye;  // the glow is drawn for this camera
#include "negative.inc"
global_settings { assumed_gamma 1.0 max_trace_level Negative_Trace_Level }
camera { location Eye look_at <0, 0, 0> right x * image_width / image_height angle 40 }
background { rgb 0 }
light_source { <-6, 8, -10> rgb 0.8 }
Negative_Struck(texture { pigment { rgb <0.35, 0.4, 0.5> } finish { ambient 0 emission 0 diffuse 0.7 specular 0.3 roughness 0.02 } })
