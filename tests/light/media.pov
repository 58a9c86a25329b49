// File: media.pov
// Description: the light-media test (tests/run.sh): one Zap_Line_Light
//   from <-1, 1, 0> to <1, 1.5, 0>, 5 samples, fade 1, over a slab of
//   scattering media (no extinction) in front of a white wall, seen
//   orthographically along z. Declare=Media=1 turns Zap_Light_Media on.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#ifndef (Media) #declare Media = 0; #end
#declare Zap_Light_Media = (Media ? on : off);
#include "zap.inc"
camera { orthographic location <0, 0, -10> look_at <0, 0, 0> right x * 4 up y * 4 }
background { rgb 0 }
Zap_Line_Light(<-1, 1, 0>, <1, 1.5, 0>, rgb 1, 1, 0.5)
box { <-2, -0.5, -1>, <2, -0.4, 1> hollow no_shadow pigment { rgbt 1 }
  interior { media { scattering { 1, rgb 0.1 extinction 0 } method 2 jitter 0 intervals 1 samples 200 } } }
plane { -z, -1.5 pigment { rgb 1 } finish { ambient 0 emission 0 diffuse 1 } }
