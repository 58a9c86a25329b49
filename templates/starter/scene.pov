// File: @NAME@.pov
// Description: a bolt over open ground at night, made by `zap new`.
//   `make` renders it (build/@NAME@.png), `make anim` animates it
//   (build/anim/@NAME@.gif); POV-Ray needs +L with zap's library
//   (`zap --library`) and the include's folder, as the Makefile gives it.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "zap.inc"
// The bolt: @NAME@.inc in a still, @NAME@-NNN.inc in frame NNN; the
// name is the spec's, @NAME@.zap, without .zap.
Zap_Include("@NAME@")
// The camera. The Makefile prefilters the bolt for it (CAMERA there):
// change both together.
#if (Zap_Prefiltered)
  camera { Zap_Camera }
#else
  camera {
    perspective
    location <-150, 15, -800>
    look_at <0, 200, 0>
    right x * image_width / image_height
    angle 50
  }
#end
object { Zap_Bolt }
// The rest, unless the bolt is rendered alone for compositing (make
// FORMAT=exr declares Zap_Bolt_Only): then the background is clear.
#if (Zap_Bolt_Only)
  background { rgbt <0, 0, 0, 1> }
#else
  background { rgb <0.002, 0.003, 0.008> }
  // The ground and what stands on it, lit by the bolt's line lights. In
  // a light group, so that in a larger scene the bolt lights only these
  // and the scene's other lights do not (global_lights off).
  light_group {
    Zap_Lights()
    plane { y, Zap_Ground
      texture {
        pigment { rgb <0.10, 0.12, 0.08> }
        normal { bumps 0.4 scale 3 }
        finish { ambient 0 emission 0 diffuse 0.8 }
      }
    }
    // a house 200 units in front of the camera, and its shadow
    box { <0, 0, 0>, <14, 9, 10>
      rotate y * 30 translate <-160, 0, -600>
      texture { pigment { rgb <0.2, 0.18, 0.15> } finish { ambient 0 emission 0 diffuse 0.8 } }
    }
    global_lights off
  }
  // The cloud base the bolt comes out of, lit from below by it; nothing
  // stands between them, so these lights cast no shadow rays.
  light_group {
    #declare Zap_Shadowless = true;
    Zap_Lights()
    #declare Zap_Shadowless = false;
    Zap_Cloud_Base(Zap_Start[0].y - 50, Zap_Start[0], 150, <0.35, 0.35, 0.6>, Zap_Main_Intensity)
    global_lights off
  }
#end
