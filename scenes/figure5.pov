// File: figure5.pov
// Description: Figure 5 of the paper: the Figure 4 bolt (light.zap) without
//   glow (Glow = 0), with a blue glow (Glow = 1) and with a red glow
//   (Glow = 2), eq. (1) alone and eq. (1) + eq. (3). `make figure5` renders
//   the three with Declare=Glow=N and puts them side by side.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#ifndef (Glow) #declare Glow = 1; #end
#switch (Glow)
  #case (1) #declare Zap_Glow_Color = rgb <0.005, 0.01, 0.03>; #break
  #case (2) #declare Zap_Glow_Color = rgb <0.03, 0.006, 0.006>; #break
#end
#include "light.inc"
background { rgb 0 }
// the lower third of the bolt, where it meets the ground
#declare Lo = <Zap_Min.x, Zap_Ground, Zap_Min.z>;
#declare Hi = <Zap_Max.x, Zap_Ground + (Zap_Max.y - Zap_Ground) / 3, Zap_Max.z>;
Zap_Frame_Camera(Lo, Hi, image_width / image_height, 0.04)
#if (Glow = 0) object { Zap_Channel } #else object { Zap_Bolt } #end
