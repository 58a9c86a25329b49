// File: figure6.pov
// Description: Figure 6 of the paper: lightning (figure6.zap) strikes a
//   train's coach, which glows from its implicit field (coach.soft) from
//   the frame the leader reaches it, following the main channel's flicker;
//   the locomotive (loco.soft) is lit by the flash. `make anim` renders the
//   30 frames; `make figure6` the still.
#version 3.7;
// the bolt's glow a tenth of Figure 4's, as in Figure 5, for the bolt and
// (match_bolt) for the coach
#declare Zap_Glow_Color = rgb <0.006, 0.01, 0.03>;
#include "zap.inc"
Zap_Include("figure6")  // figure6.inc, or frame Zap_Frame's figure6-NNN.inc
// the coach glows in g scaled to the glow's visible brightness
#declare Coach_Glow_M = Zap_Glow_Color * 20;
#declare Eye = <818, 1057.8, 3774>;
#declare Zap_Glow_Camera = Eye;  // the coach's glow is drawn for this camera
#include "coach.inc"
#include "loco.inc"
global_settings { assumed_gamma 1.0 max_trace_level Coach_Trace_Level }
// make figure6 prefilters the still's bolt for this camera (the Makefile's
// FIGURE6_CAMERA), as its animation's frames are
#if (Zap_Prefiltered)
  camera { Zap_Camera }
#else
  camera {
    perspective
    location Eye
    look_at <829, 1060.5, 3800>
    right x * image_width / image_height
    angle 56
  }
#end
background { rgb <0.003, 0.004, 0.008> }
object { Zap_Bolt }
Zap_Lights()
#declare Paint = texture {
  pigment { rgb <0.45, 0.12, 0.08> }
  finish { ambient 0 emission 0 diffuse 0.7 specular 0.4 roughness 0.01 }
}
Coach_Struck(Paint)
object { Loco_Surface texture { Paint } }
// rails and the ground
#for (Z, -1, 1, 2)
  box { <780, 1055, 3800 + Z * 0.75 - 0.06>, <880, 1055.12, 3800 + Z * 0.75 + 0.06>
    pigment { rgb 0.5 } finish { ambient 0 emission 0 diffuse 0.6 specular 0.5 } }
#end
plane { y, Zap_Ground
  pigment { rgb <0.12, 0.12, 0.1> }
  normal { bumps 0.3 scale 0.3 }
  finish { ambient 0 emission 0 diffuse 0.8 }
}
