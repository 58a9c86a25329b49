// File: figure8.pov
// Description: Figure 8 of the paper, lightning over a plane of water: the
//   Figure 4 bolt (light.zap) strikes rippled water, which mirrors the
//   channel and its glow and is lit by the flash through the bolt's line
//   lights. `make figure8` renders it.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 6 }
// a glow a tenth of Figure 4's, as in Figure 5, so the channel stays visible
#declare Zap_Glow_Color = rgb <0.006, 0.01, 0.03>;
#ifndef (Flash) #declare Flash = 1; #end
#include "zap.inc"
Zap_Include("light")  // light.inc, or frame Zap_Frame's light-NNN.inc
#declare Zap_Light_Color = Zap_Light_Color * Flash;
// make figure8 and its animation prefilter the bolt for this camera (the
// Makefile's FIGURE8_CAMERA)
#if (Zap_Prefiltered)
  camera { Zap_Camera }
#else
  camera {
    perspective
    location <Zap_Target.x - 40, Zap_Ground + 8, Zap_Target.z - 200>
    look_at <Zap_Target.x - 5, Zap_Ground + 22, Zap_Target.z>
    right x * image_width / image_height
    angle 52
  }
#end
background { rgb <0.003, 0.004, 0.008> }
object { Zap_Bolt }
Zap_Lights()
// the water: a dark, rippled mirror (Fresnel reflection) that takes the
// flash as a little diffuse light and as highlights on the ripples
plane { y, Zap_Ground
  pigment { rgb <0.1, 0.13, 0.15> }
  normal { bumps 0.4 scale <4, 1, 0.8> turbulence 0.3 }
  finish {
    ambient 0 emission 0 diffuse 0.5
    specular 0.8 roughness 0.002
    reflection { 0.02, 1 fresnel on }
    conserve_energy
  }
  interior { ior 1.33 }
}
