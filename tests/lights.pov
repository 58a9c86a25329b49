// File: lights.pov
// Description: a bolt's lights alone on a white diffuse plane, seen
//   straight down (bolt.inc, any bolt). Pixel (i, j) of a W x H image is
//   the plane's point <View_X0 + (i + 0.5) View_S / W, Plane_Y, View_Z0 - (j + 0.5) View_S / W>.
//   Declare=View_X0, View_Z0, View_S (defaults: the bolt's box); Declare=Plane_Y (the
//   ground).
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "bolt.inc"
#ifndef (View_S) #declare View_S = max(Zap_Max.x - Zap_Min.x, Zap_Max.z - Zap_Min.z) * 1.2; #end
#ifndef (View_X0) #declare View_X0 = (Zap_Min.x + Zap_Max.x - View_S) / 2; #end
#ifndef (View_Z0) #declare View_Z0 = (Zap_Min.z + Zap_Max.z + View_S) / 2; #end
#ifndef (Plane_Y) #declare Plane_Y = Zap_Ground; #end
// no look_at: the image's x runs along right, its rows down along -up
camera {
  orthographic
  location <View_X0 + View_S / 2, Plane_Y + 1, View_Z0 - View_S / 2 * image_height / image_width>
  direction -y
  right x * View_S
  up z * View_S * image_height / image_width
}
Zap_Lights()
plane { y, Plane_Y
  pigment { rgb 1 }
  finish { ambient 0 emission 0 diffuse 1 brilliance 1 specular 0 phong 0 }
}
