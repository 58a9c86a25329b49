// File: tests/bench/still.pov
// Description: make bench's still: bolt.inc through camera.inc (zap render's
//   --pov-camera) as zap draws it and as a POV-Ray user would by hand.
//   Kind 0: zap's channel and glow (the default still); 1: zap's channel
//   alone; 2: one emission-media cylinder per segment with POV-Ray's
//   default media settings; 3: opaque cylinders with an emission finish.
//   Kinds 2 and 3 take the green channel's w and n (10 in Figure 4) and
//   colour m l; kind 2's emission is scaled so that its peak across the
//   channel is m l, as eq. (1) has it.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "bolt.inc"
#include "camera.inc"
#include "transforms.inc"
#ifndef (Kind) #declare Kind = 0; #end
background { rgb 0 }

#switch (Kind)
#case (0) object { Zap_Bolt } #break
#case (1) object { Zap_Channel } #break
#case (2)
  // the profile exp(-(r/w)^n) around the y axis, out to r = 1.25 w
  #declare Naive_N = Zap_N.y;
  // the integral of exp(-|s|^n) over s, 2 Gamma(1 + 1/n), by the midpoint rule
  #declare Naive_Across = 0;
  #for (K, 0, 999) #declare Naive_Across = Naive_Across + 2 * exp(-pow((K + 0.5) / 500, Naive_N)) / 500; #end
  union {
    #for (I, 0, Zap_Count - 1)
      #local W = Zap_W[I].y;
      #local L = vlength(Zap_End[I] - Zap_Start[I]);
      cylinder { 0, y * L, 1.25 * W
        hollow no_shadow pigment { rgbt 1 }
        interior { media {
          emission Zap_M * Zap_Life[I] / (Naive_Across * W)
          density { function { min(exp(-pow(sqrt(x * x + z * z) / W, Naive_N)), 0.9999) } }
        } }
        Reorient_Trans(y, Zap_End[I] - Zap_Start[I])
        translate Zap_Start[I]
      }
    #end
  }
#break
#case (3)
  union {
    #for (I, 0, Zap_Count - 1)
      cylinder { Zap_Start[I], Zap_End[I], Zap_W[I].y
        pigment { rgb Zap_M * Zap_Life[I] } finish { emission 1 diffuse 0 ambient 0 } no_shadow }
    #end
  }
#break
#end
