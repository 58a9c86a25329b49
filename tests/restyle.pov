// zap.inc's container and media macros restyle every container of a bolt:
// redefined after zap.inc and before the include, each reaches them all.
// Declare=Style=0 draws the bolt as it comes; 1 hides every container from
// the camera (no_image); 2 and 3 zero the channel's and the glow's media
// (a second density multiplies the first) and draw that part alone. The
// test expects light only from 0.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "zap.inc"
#ifndef (Style) #declare Style = 0; #end
#switch (Style)
  #case (1)
    #macro Zap_Container() hollow no_shadow pigment { rgbt 1 } no_image #end
  #break
  #case (2)
    #macro Zap_Channel_Media(Samples) method 2 intervals 2 samples 5 jitter 0 density { rgb 0 } #end
  #break
  #case (3)
    #macro Zap_Glow_Media() method 2 intervals 1 samples 3 jitter 0 density { rgb 0 } #end
  #break
#end
#include "bolt.inc"
background { rgb 0 }
Zap_Frame_Camera(Zap_Min, Zap_Max, image_width / image_height, 0.06)
#switch (Style)
  #case (2) object { Zap_Channel } #break
  #case (3) object { Zap_Glow } #break
  #else object { Zap_Bolt }
#end
