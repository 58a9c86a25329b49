// File: glow.pov
// Description: an implicit model's glow alone (model.inc) under the camera
//   of zap render --pov-camera (camera.inc): a black surface, a black
//   background, no lights, so every pixel is the glow. Declare=Bolt=1
//   includes bolt.inc first, whose frame the glow then follows.
#version 3.7;
#ifndef (Bolt) #declare Bolt = 0; #end
#if (Bolt) #include "bolt.inc" #end
#include "model.inc"
global_settings { assumed_gamma 1.0 max_trace_level Model_Trace_Level }
#include "camera.inc"
background { rgb 0 }
Model_Struck(texture { pigment { rgb 0 } finish { ambient 0 emission 0 diffuse 0 } })
