// File: zap.inc
// Description: defaults and macros shared by the includes that zap writes.
//   Declare any Zap_ default below before including a bolt to restyle it.
// Last updated: 2026-12-14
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
// A bolt include's P_Skeleton() calls this for each run of segments with a
// length: segments From to To - 1 as cylinders of the arrays' ends.
// Input:  Start, End, W  the include's P_Start, P_End and P_W
//         From, To       the run, e.g. 0, P_Count
#macro Zap_Skeleton_Range(Start, End, W, From, To)
  #local Zap_I = From;
  #while (Zap_I < To)
    cylinder { Start[Zap_I], End[Zap_I], W[Zap_I].x * Zap_Skeleton_Scale }
    #local Zap_I = Zap_I + 1;
  #end
#end

// Shading (README, "Shading"). Every container of a bolt's media gets
// Zap_Container(), the channel's media Zap_Channel_Media() and the glow's
// Zap_Glow_Media(): a bolt's include calls each once (on its P_Channel
// and P_Glow unions, whose containers take the settings, and into the
// media that each container's media copies), since every call from
// another file makes POV-Ray open this one again. Method 2 without
// jitter samples evenly and is exact for these smooth densities. POV-Ray
// samples the stretch of a ray between two surfaces with the settings of
// the media there that has the most intervals, so the channel's 2
// intervals of Zap_Channel_Samples govern wherever a channel is: 2 x 10
// samples reproduce the sharp n = 10 profile to about 3e-4. Where only
// glow is, its Zap_Glow_Samples (in 1 interval) govern: the glow is a
// Gaussian W wide, smooth on the scale of a sample.
#ifndef (Zap_Channel_Samples) #declare Zap_Channel_Samples = 10; #end
#ifndef (Zap_Glow_Samples) #declare Zap_Glow_Samples = 6; #end
#if (Zap_Channel_Samples < 1 | Zap_Glow_Samples < 1)
  #error "zap.inc: Zap_Channel_Samples and Zap_Glow_Samples must be >= 1"
#end
#if (Zap_Channel_Samples < 5)
  #warning "zap.inc: Zap_Channel_Samples below 5 undersamples the channel's rim"
#end
// The confidence changes nothing seen: it only sets the thresholds for the
// extra samples that "samples N" (as many at most as at least) never takes.
// But POV-Ray works them out for every piece of every container as a
// scene places the bolt, one per sample, and near 1 they cost it a tenth
// of what they do at the default 0.9.
#macro Zap_Container() hollow no_shadow pigment { rgbt 1 } #end
#macro Zap_Channel_Media()
  method 2 intervals 2 samples Zap_Channel_Samples jitter 0 confidence 0.999999999999
#end
#macro Zap_Glow_Media()
  method 2 intervals 1 samples Zap_Glow_Samples jitter 0 confidence 0.999999999999
#end

// Lights (README, "Lights"). A bolt include's P_Lights() calls this once per
// line light. POV-Ray puts an area light's N samples on its axis from end to
// end, each with 1/N of the light; the axis here is (N-1)/N of the segment,
// so the samples stand at the middles of N equal parts (the midpoint rule).
// Each sample shades on its own (area_illumination) and falls off as
// 2 / (1 + (d / Fade)^2), the paper's 1/d^2 made finite at the channel.
// The lights leave media alone unless Zap_Light_Media is on: the bolt's
// own media only emits, and scattering media in a scene would multiply
// the cost by the light count.
// Input:  A, B     the line's ends, e.g. <0, 10, 0>, <1, 0, 0>
//         Colour   its whole light, e.g. rgb 0.3
//         Fade     fade_distance, e.g. 15
//         Spacing  the longest stretch one sample stands for, e.g. 3.84
#ifndef (Zap_Light_Media) #declare Zap_Light_Media = off; #end
#macro Zap_Line_Light(A, B, Colour, Fade, Spacing)
  #local Zap_N = max(2, ceil(vlength(B - A) / Spacing));
  light_source { (A + B) / 2, Colour
    #if (vlength(B - A) > 0)
      area_light (B - A) * (Zap_N - 1) / Zap_N, <0, 0, 0>, Zap_N, 1
      area_illumination on
    #end
    fade_distance Fade fade_power 2
    media_interaction Zap_Light_Media
  }
#end

// Animation (README, "Animation"). Zap_Frame is the frame being rendered:
// make passes Declare=Zap_Frame=N; in POV-Ray's own animation loop
// (+KFI/+KFF, the scenes' .ini files) it is frame_number; in a still, 0.
// Zap_Include("light") then includes light.inc in a still and frame N's
// light-NNN.inc (from zap bolt --frame N) in an animation.
// Input:  Name  the include's name without ".inc", e.g. "light"
#ifndef (Zap_Frame) #declare Zap_Frame = (clock_on ? frame_number : 0); #end
#macro Zap_Include(Name)
  #if (Zap_Frame > 0)
    #include concat(Name, "-", str(Zap_Frame, -3, 0), ".inc")
  #else
    #include concat(Name, ".inc")
  #end
#end

// Glowing objects (README, "Glowing objects"). A model include's glow is
// nested blob shells; each is a surface almost wholly transparent whose
// emission adds Colour to every ray that crosses it: POV-Ray scales a
// surface's emission by its opacity, 1 - Zap_Shell_Transmit, so the
// emission is divided by it, and what lies behind a shell is dimmed by
// that opacity (1e-4) per crossing. Each crossing costs a trace level.
// Input:  Colour  the light a crossing adds, e.g. rgb 0.01
#ifndef (Zap_Shell_Transmit) #declare Zap_Shell_Transmit = 1 - 1e-4; #end
#macro Zap_Shell_Texture(Colour)
  texture {
    pigment { rgbt <1, 1, 1, Zap_Shell_Transmit> }
    finish { emission Colour / (1 - Zap_Shell_Transmit) ambient 0 diffuse 0 specular 0 phong 0 }
  }
#end
#macro Zap_Shell(Colour) hollow no_shadow Zap_Shell_Texture(Colour) #end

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
