// File: zap.inc
// Description: defaults and macros shared by the includes that zap writes.
//   Declare any Zap_ default below before including a bolt to restyle it.
// Last updated: 2026-12-13
#ifndef (Zap_Inc_Temp)
#declare Zap_Inc_Temp = version;
#version 3.7;

// Skeleton (Figure 2): each segment as a thin cylinder of radius
// w (its red half-width) times Zap_Skeleton_Scale, glowing in
// Zap_Skeleton_Color and casting no shadow.
#ifndef (Zap_Skeleton_Scale) #declare Zap_Skeleton_Scale = 1; #end
#ifndef (Zap_Skeleton_Color) #declare Zap_Skeleton_Color = rgb <0.85, 0.9, 1>; #end
#ifndef (Zap_Skeleton_Texture)
  #declare Zap_Skeleton_Texture = texture {
    pigment { Zap_Skeleton_Color }
    finish { emission 1 diffuse 0 ambient 0 specular 0 }
  }
#end
#if (Zap_Skeleton_Scale <= 0)
  #error "zap.inc: Zap_Skeleton_Scale must be > 0"
#end

// Camera that frames a bolt's bounding box from the front (looking along +z),
// with a margin.
// Input:  Lo, Hi     the box, e.g. Zap_Min, Zap_Max
//         Aspect     image width / height, e.g. image_width/image_height
//         Margin     fraction added on every side, e.g. 0.08
// Output: a perspective camera of 30 degrees
#macro Zap_Frame_Camera(Lo, Hi, Aspect, Margin)
  #if (Aspect <= 0) #error "Zap_Frame_Camera: Aspect must be > 0" #end
  #local Zap_C = (Lo + Hi) / 2;
  #local Zap_S = (Hi - Lo) * (1 + 2 * Margin);
  #local Zap_H = max(Zap_S.y, Zap_S.x / Aspect, 1e-6);
  #local Zap_D = Zap_H / 2 / tan(radians(15)) * 1.0;
  camera {
    perspective
    location Zap_C - z * (Zap_D + Zap_S.z / 2)
    look_at Zap_C
    right x * Aspect
    up y
    angle degrees(2 * atan(tan(radians(15)) * Aspect))
  }
#end

#version Zap_Inc_Temp;
#end
