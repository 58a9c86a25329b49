// File: storm.pov
// Description: make anim SCENE=storm: the storm of storm.zap over flat
//   country at night, under a cloud base 8 below the storm's cloud, lit
//   from inside around the brightest flash; each frame's include
//   (storm-NNN.inc, from zap bolt --frame N) holds the flashes alive then.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "zap.inc"
Zap_Include("storm")  // storm.inc, or frame Zap_Frame's storm-NNN.inc
// make prefilters the flashes for this camera (the Makefile's STORM_CAMERA)
#if (Zap_Prefiltered)
  camera { Zap_Camera }
#else
  camera {
    perspective
    location <0, 15, -80>
    look_at <0, 75, 500>
    right x * image_width / image_height
    angle 70
  }
#end
background { rgb <0.002, 0.003, 0.008> }
object { Zap_Bolt }
Zap_Lights()
light_group {
  #declare Zap_Shadowless = true;
  Zap_Lights()
  #declare Zap_Shadowless = false;
  Zap_Cloud_Base(Zap_Cloud - 8, Zap_Flash_Point, 300, <0.35, 0.35, 0.6>, Zap_Main_Intensity)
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
// low hills along the horizon, and a mast the upward flashes could leave
sphere { 0, 1 scale <900, 60, 300> translate <-500, -20, 1400> texture { Dark } }
sphere { 0, 1 scale <1100, 45, 300> translate <600, -15, 1500> texture { Dark } }
