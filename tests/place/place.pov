// File: place.pov
// Description: the placement test (tests/run.sh): bolt.inc's bolt, its
//   lights, a ground and a ball, seen from the front. Placed=1 declares
//   Zap_Place = transform { scale 3 translate <5, 0, 2> } before the
//   include (tests/place/unit.zap), which then matches the same bolt
//   written at that scale (tests/place/scaled.zap) with Placed=0.
//   Placed=2 scales one axis more than the others, which is refused.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#ifndef (Placed) #declare Placed = 0; #end
#if (Placed = 1) #declare Zap_Place = transform { scale 3 translate <5, 0, 2> } #end
#if (Placed = 2) #declare Zap_Place = transform { scale <3, 3, 2> } #end
#include "zap.inc"
#include "bolt.inc"
camera { location <5, 12, -60> look_at <5, 14, 2> angle 40 }
background { rgb 0 }
object { Zap_Bolt }
Zap_Lights()
plane { Zap_Up, Zap_Ground pigment { rgb 1 } finish { ambient 0 emission 0 diffuse 1 } }
sphere { <12, 3, -4>, 3 pigment { rgb <1, 0.8, 0.6> } finish { ambient 0 emission 0 diffuse 1 } }
#if (vlength(Zap_Target - <5, 0, 2>) > 1e-9 | abs(Zap_Ground) > 1e-9) #error "zap: the placed points are not the scene's" #end
