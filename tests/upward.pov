// File: upward.pov
// Description: the view straight up the main channel from ground zero, the
//   worst case for the media containers a ray crosses (bolt.inc, any bolt).
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "bolt.inc"
#declare Last_Main = -1;
#for (I, 0, Zap_Count - 1)
  #if (Zap_Level[I] = 0) #declare Last_Main = I; #end
#end
// a bolt prefiltered for this camera (make bench) brings it as Zap_Camera
#if (Zap_Prefiltered)
  camera { Zap_Camera }
#else
  camera {
    location Zap_End[Last_Main] + <0, 0.01, 0>
    look_at Zap_Start[0]
    angle 40
  }
#end
background { rgb 0 }
object { Zap_Bolt }
