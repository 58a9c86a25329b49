// File: media.pov
// Description: the shading tests' scene: the bolt in bolt.inc seen by the
//   camera that `zap render --pov-camera` wrote to camera.inc, on black.
//   Declare=Part=1 renders the channel only, Part=2 the glow only;
//   Declare=Fog=D sees it through black fog of distance D, and with
//   Declare=Absorb=1 through an absorbing atmosphere as dense instead.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "camera.inc"
#ifdef (Fog)
  #ifdef (Absorb) media { absorption 1 / Fog } #else fog { rgb 0 distance Fog } #end
  #declare Zap_Fog_Distance = Fog;
  #declare Zap_Fog_Camera = Zap_Camera_Location;
  #ifdef (Zap_Camera_Direction) #declare Zap_Fog_Direction = Zap_Camera_Direction; #end
#end
#include "bolt.inc"
background { rgb 0 }
#ifndef (Part) #declare Part = 0; #end
#switch (Part)
  #case (1) object { Zap_Channel } #ifdef (Zap_Fog_Cuts) object { Zap_Fog_Cuts } #end #break
  #case (2) object { Zap_Glow } #ifdef (Zap_Fog_Cuts) object { Zap_Fog_Cuts } #end #break
  #else object { Zap_Bolt }
#end
