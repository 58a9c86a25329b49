// File: glow-surface.pov
// Description: a model's surface seen through its glow's shells drawn for
//   the camera (Declare=Shells=1), against its surface alone (0): each
//   pixel is the surface's own emission, graded in z so that a front seen
//   as a back would show. The glow is black (Model_Glow_M = 0).
#version 3.7;
#declare Zap_Glow_Camera = <0, 1.2, -9>;
#declare Model_Glow_M = rgb 0;
#include "model.inc"
global_settings { assumed_gamma 1.0 max_trace_level Model_Trace_Level }
camera { location Zap_Glow_Camera look_at 0 right x * image_width / image_height angle 40 }
background { rgb 0 }
#declare Graded = texture {
  pigment { gradient z color_map { [0 rgb 0] [1 rgb 1] } scale 8 translate -4 * z }
  finish { emission 1 ambient 0 diffuse 0 specular 0 }
}
#if (Shells) Model_Struck(Graded) #else object { Model_Surface texture { Graded } } #end
