// File: rods.pov
// Description: make rods: scenes/rods.zap's town at night, one seed a
//   still (rods.inc, from zap bolt --seed N): the solids the spec lists,
//   drawn to match it, and a spark where the bolt struck (Zap_Strike_Point;
//   Zap_Struck says what, -1 for the ground).
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "zap.inc"
#include "rods.inc"
#include "tree.inc"
// make prefilters the bolt for this camera (the Makefile's RODS_CAMERA)
#if (Zap_Prefiltered)
  camera { Zap_Camera }
#else
  camera { perspective location <0, 22, -70> look_at <0, 30, 0> right x * image_width / image_height angle 72 }
#end
object { Zap_Bolt }
background { rgb <0.002, 0.003, 0.008> }
#declare Wall = texture { pigment { rgb <0.30, 0.28, 0.25> } finish { ambient 0 emission 0 diffuse 0.8 } }
#declare Metal = texture { pigment { rgb 0.5 } finish { ambient 0 emission 0 diffuse 0.5 specular 0.6 } }
#declare Leaf = texture { pigment { rgb <0.08, 0.16, 0.06> } finish { ambient 0 emission 0 diffuse 0.8 } }
#declare Bark = texture { pigment { rgb <0.15, 0.10, 0.06> } finish { ambient 0 emission 0 diffuse 0.8 } }
light_group {
  Zap_Lights()
  plane { y, Zap_Ground
    texture { pigment { rgb <0.10, 0.12, 0.08> } normal { bumps 0.4 scale 3 } finish { ambient 0 emission 0 diffuse 0.8 } }
  }
  // as scenes/rods.zap lists them
  cylinder { <-14, 0, 0>, <-14, 14, 0>, 0.25 texture { Metal } }
  cylinder { <13, 0, 4>, <13, 8, 4>, 0.25 texture { Metal } }
  object { Tree_Surface texture { Leaf } }
  cylinder { <1, 0, 8>, <1, 5, 8>, 0.4 texture { Bark } }
  box { <-17, 0, -3>, <-11, 8, 3> texture { Wall } }
  box { <9, 0, 0>, <17, 5, 8> texture { Wall } }
  global_lights off
}
// the spark: a small ball of the channel's colour where the bolt struck
sphere { Zap_Strike_Point, 0.6 hollow no_shadow
  pigment { rgbt 1 } finish { ambient 0 diffuse 0 }
  interior { media { emission 6 * Zap_Channel_Color density { spherical } } }
  scale 1
}
