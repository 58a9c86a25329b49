// File: prefilter.pov
// Description: the prefilter tests' scene (tests/run.sh): the default
//   still's bolt through its own camera, Part=1 its channel alone.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "light.inc"
background { rgb 0 }
#if (Zap_Prefiltered)
  camera { Zap_Camera }
#else
  Zap_Frame_Camera(Zap_Min, Zap_Max, image_width / image_height, 0.06)
#end
#ifndef (Part) #declare Part = 0; #end
#if (Part = 1) object { Zap_Channel } #else object { Zap_Bolt } #end
