// File: glow.pov
// Description: an implicit model's glow alone (model.inc) under the camera
//   of zap render --pov-camera (camera.inc): a black surface, a black
//   background, no lights, so every pixel is the glow. Declare=Bolt=1
//   includes bolt.inc first, whose frame the glow then follows.
//   Declare=Ex=..,Ey=..,Ez=.. draws the glow for the camera there
//   (Zap_Glow_Camera), and Dx, Dy, Dz for an orthographic one's direction.
#version 3.7;
#ifdef (Ex) #declare Zap_Glow_Camera = <Ex, Ey, Ez>; #end
#ifdef (Dx) #declare Zap_Glow_Direction = <Dx, Dy, Dz>; #end
#ifndef (Bolt) #declare Bolt = 0; #end
#if (Bolt) #include "bolt.inc" #end
#include "model.inc"
global_settings { assumed_gamma 1.0 max_trace_level Model_Trace_Level }
#include "camera.inc"
background { rgb 0 }
Model_Struck(texture { pigment { rgb 0 } finish { ambient 0 emission 0 diffuse 0 } })
