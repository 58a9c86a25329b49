// File: tests/bench/landscape.pov
// Description: make bench's landscape, a scene as a user writes one: a
//   tree struck by bolt.inc (landscape.zap), a house, the ground, the
//   bolt's lights in a light group with the tree and the house, and a dim
//   moon for the rest. Bolts=2 adds bolt2.inc (prefix Zap2, another seed)
//   striking the ground behind the house; Lights=0 leaves the lights out.
//   The camera is the one bolt.inc and bolt2.inc are prefiltered for.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#ifndef (Bolts) #declare Bolts = 1; #end
#ifndef (Lights) #declare Lights = 1; #end
#declare Zap_Glow_Color = rgb <0.006, 0.01, 0.03>;
#declare Zap2_Glow_Color = Zap_Glow_Color;
#include "zap.inc"
#include "bolt.inc"
#if (Bolts > 1) #include "bolt2.inc" #end
camera { Zap_Camera }
background { rgb <0.003, 0.004, 0.008> }
light_source { <-2000, 3000, -1000> rgb 0.02 }
#declare Base = <Zap_Target.x, Zap_Ground, Zap_Target.z>;
#declare Bark = texture { pigment { rgb <0.3, 0.22, 0.15> } finish { ambient 0 emission 0 diffuse 0.8 } }
#declare Leaves = texture { pigment { rgb <0.1, 0.25, 0.08> } normal { bumps 0.5 scale 0.3 }
  finish { ambient 0 emission 0 diffuse 0.7 } }
#declare Tree = union {
  cone { Base, 0.35, Base + y * 7, 0.15 texture { Bark } }
  #for (I, 0, 6)
    sphere { Base + <1.6 * sin(I * 2.4), 6 + 0.6 * I, 1.6 * cos(I * 2.4)>, 1.8 - 0.15 * I texture { Leaves } }
  #end
}
#declare House = union {
  box { <0, 0, 0>, <8, 4, 6> }
  prism { linear_sweep linear_spline 0, 6, 4, <-0.4, 4>, <8.4, 4>, <4, 6.5>, <-0.4, 4>
    rotate -x * 90 translate z * 6 }
  box { <3.3, 0, -0.05>, <4.7, 2.4, 0.01> pigment { rgb <0.25, 0.15, 0.1> } }
  texture { pigment { rgb <0.6, 0.55, 0.5> } finish { ambient 0 emission 0 diffuse 0.8 } }
  translate Base + <-18, 0, 4>
}
#declare Ground = plane { y, Zap_Ground
  pigment { rgb <0.12, 0.14, 0.08> }
  normal { bumps 0.3 scale 0.5 }
  finish { ambient 0 emission 0 diffuse 0.8 }
}
object { Zap_Bolt }
#if (Bolts > 1) object { Zap2_Bolt } #end
#if (Lights)
  light_group {
    Zap_Lights()
    #if (Bolts > 1) Zap2_Lights() #end
    object { Tree } object { House } object { Ground }
    global_lights on
  }
#else
  object { Tree } object { House } object { Ground }
#end
