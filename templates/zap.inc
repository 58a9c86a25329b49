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

// Shading (README, "Shading"). Every container of a bolt's media gets
// Zap_Container() and every media Zap_Media(): method 2 without jitter
// is exact for these smooth densities, and Zap_Media_Samples = 20 per
// interval reproduces the sharp n = 10 profile to about 3e-4.
#ifndef (Zap_Media_Samples) #declare Zap_Media_Samples = 20; #end
#if (Zap_Media_Samples < 1) #error "zap.inc: Zap_Media_Samples must be >= 1" #end
#if (Zap_Media_Samples < 10)
  #warning "zap.inc: Zap_Media_Samples below 10 undersamples the channel's rim"
#end
#macro Zap_Container() hollow no_shadow pigment { rgbt 1 } #end
#macro Zap_Media() method 2 intervals 1 samples Zap_Media_Samples jitter 0 #end

// The generated densities call these with arguments that zap has reduced
// to a few multiplications: POV-Ray's functions have no local variables,
// and every nested call costs about as much as an exp().
//
// Distance from a point to a segment.
// Input:  T    (p - a) . u, the point's position along the segment's
//              unit direction u from its start a, e.g. 0.1
//         D2   |p - a|^2, e.g. 0.05
//         L    the segment's length, e.g. 0.2
// Output: the shortest distance from p to the segment (eq. (1)'s d_i)
#declare Zap_Seg_Dist = function(T, D2, L) {
  sqrt(max(D2 - 2 * T * min(max(T, 0), L) + pow(min(max(T, 0), L), 2), 0))
}

// Glow of a run of short segments along a chord: eq. (3) summed, as a line
// integral, is the segments' Gaussians convolved along the chord with their
// life l, here l(t) = l0 (1 + B t/W) along it:
// exp(-(r/W)^2) [(1 + B t/W) (erf(t/W) - erf((t-L)/W)) / 2
//                + B (exp(-(t/W)^2) - exp(-((t-L)/W)^2)) / (2 sqrt(pi))],
// with erf(x) taken as tanh(1.1295 x + 0.1 x^3) (error below 3e-4).
// Input:  S    t / W, the position along the chord in glow widths, e.g. 0.5
//         D2   |p - a|^2 / W^2, e.g. 1.2
//         Lw   the chord's length / W, e.g. 0.8
//         B    the life's slope, e.g. -0.2 (0: constant life)
// Output: at most max(1, 1 + B Lw); its line integral across the middle
//         of a long chord of constant life is W sqrt(pi) exp(-(d/W)^2)
#declare Zap_Glow_Piece = function(S, D2, Lw, B) {
  exp(min(S * S - D2, 0)) * ((1 + B * S) * 0.5 * (tanh(S * (1.1295 + 0.1 * S * S))
    - tanh((S - Lw) * (1.1295 + 0.1 * (S - Lw) * (S - Lw))))
    + B * 0.28209479177 * (exp(-S * S) - exp(-(S - Lw) * (S - Lw))))
}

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
