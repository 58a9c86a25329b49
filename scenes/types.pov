// File: types.pov
// Description: make types: one kind of discharge a still, Declare=Kind=0
//   to 4 (KIND.inc, from scenes/types/KIND.zap), all under one cloud base
//   at height 96 over flat ground at night, seen from the same camera; the
//   upward bolt leaves the top of a mast.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#ifndef (Kind) #declare Kind = 0; #end
#include "zap.inc"
#switch (Kind)
  #case (0) #include "cloud_to_ground.inc" #break
  #case (1) #include "ground_to_cloud.inc" #break
  #case (2) #include "cloud_to_cloud.inc" #break
  #case (3) #include "cloud_to_air.inc" #break
  #case (4) #include "intracloud.inc" #break
  #else #error "types.pov: expected Kind 0 to 4"
#end
#declare Mast = (Kind = 1);
// make prefilters the bolt for this camera (the Makefile's TYPES_CAMERA)
#if (Zap_Prefiltered)
  camera { Zap_Camera }
#else
  camera {
    perspective
    location <0, 20, -230>
    look_at <0, 52, 0>
    right x * image_width / image_height
    angle 50
  }
#end
object { Zap_Bolt }
background { rgb <0.002, 0.003, 0.008> }
Zap_Lights()
light_group {
  #declare Zap_Shadowless = true;
  Zap_Lights()
  #declare Zap_Shadowless = false;
  Zap_Cloud_Base(96, Zap_Start[0], 120, <0.35, 0.35, 0.6>, Zap_Main_Intensity)
  global_lights off
}
#declare Dark = texture {
  pigment { rgb <0.08, 0.09, 0.07> }
  finish { ambient 0 emission 0 diffuse 0.8 }
}
plane { y, Zap_Ground
  texture {
    pigment { rgb <0.10, 0.12, 0.08> }
    normal { bumps 0.4 scale 3 }
    finish { ambient 0 emission 0 diffuse 0.8 }
  }
}
#if (Mast)
  // a lattice mast's silhouette, its top where the upward leader starts
  cone { <Zap_Start[0].x, Zap_Ground, Zap_Start[0].z>, 1.2, Zap_Start[0], 0.25 texture { Dark } }
#end
