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

// Distance from <X, Y, Z> to the segment from A along unit U, length L.
// Input:  X, Y, Z     the point
//         Ax, Ay, Az  the segment's start, e.g. 0, 0, 0
//         Ux, Uy, Uz  its unit direction, e.g. 0, 1, 0
//         L           its length, e.g. 0.2
// Output: the shortest distance (eq. (1)'s d_i for a perpendicular ray)
// (The helpers bind intermediate values as arguments: POV-Ray's functions
// have no local variables.)
#declare Zap_Seg_D3 = function(Px, Py, Pz, Ux, Uy, Uz, T) {
  sqrt((Px - Ux * T) * (Px - Ux * T) + (Py - Uy * T) * (Py - Uy * T)
     + (Pz - Uz * T) * (Pz - Uz * T))
}
#declare Zap_Seg_D2 = function(Px, Py, Pz, Ux, Uy, Uz, L) {
  Zap_Seg_D3(Px, Py, Pz, Ux, Uy, Uz, min(max(Px * Ux + Py * Uy + Pz * Uz, 0), L))
}
#declare Zap_Seg_D = function(X, Y, Z, Ax, Ay, Az, Ux, Uy, Uz, L) {
  Zap_Seg_D2(X - Ax, Y - Ay, Z - Az, Ux, Uy, Uz, L)
}

// erf(X), Abramowitz and Stegun 7.1.26 (error below 1.5e-7).
#declare Zap_Erf_T = function(T, X) {
  1 - T * (0.254829592 + T * (-0.284496736 + T * (1.421413741
        + T * (-1.453152027 + T * 1.061405429)))) * exp(-X * X)
}
#declare Zap_Erf = function(X) {
  select(X, -Zap_Erf_T(1 / (1 - 0.3275911 * X), X), Zap_Erf_T(1 / (1 + 0.3275911 * X), X))
}

// Glow of a run of short segments along a chord (eq. (3) summed, as a
// line integral): Gaussians of half-width 1/Iw convolved along the chord.
// Input:  X, Y, Z, Ax .. Uz, L  as for Zap_Seg_D (the chord)
//         Iw                    1 / W, e.g. 1/3.84
// Output: in [0, 1]; its line integral across the middle is
//         W sqrt(pi) exp(-(d/W)^2)
#declare Zap_Glow_Run3 = function(T, R2, L, Iw) {
  exp(-max(R2 - T * T, 0) * Iw * Iw) * 0.5 * (Zap_Erf(T * Iw) - Zap_Erf((T - L) * Iw))
}
#declare Zap_Glow_Run2 = function(Px, Py, Pz, Ux, Uy, Uz, L, Iw) {
  Zap_Glow_Run3(Px * Ux + Py * Uy + Pz * Uz, Px * Px + Py * Py + Pz * Pz, L, Iw)
}
#declare Zap_Glow_Run = function(X, Y, Z, Ax, Ay, Az, Ux, Uy, Uz, L, Iw) {
  Zap_Glow_Run2(X - Ax, Y - Ay, Z - Az, Ux, Uy, Uz, L, Iw)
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
