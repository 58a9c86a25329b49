// File: media.pov
// Description: the shading tests' scene: the bolt in bolt.inc seen by the
//   camera that `zap render --pov-camera` wrote to camera.inc, on black.
//   Declare=Part=1 renders the channel only, Part=2 the glow only.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "camera.inc"
#include "bolt.inc"
background { rgb 0 }
#ifndef (Part) #declare Part = 0; #end
#switch (Part)
  #case (1) object { Zap_Channel } #break
  #case (2) object { Zap_Glow } #break
  #else object { Zap_Bolt }
#end
