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
// intervals of samples govern wherever a channel is: each include passes
// its own count (P_Channel_Samples_Needed: 10; 1.5 n above n = 10, as the
// sharper rim needs; 20 below n = 2, whose density peaks on the axis), and
// a scene's Zap_Channel_Samples, if declared, overrides every bolt's.
// Where only glow is, its Zap_Glow_Samples (in 1 interval) govern: the
// glow is a Gaussian W wide, smooth on the scale of a sample.
#ifndef (Zap_Glow_Samples) #declare Zap_Glow_Samples = 6; #end
#if (Zap_Glow_Samples < 1)
  #error "zap.inc: Zap_Glow_Samples must be >= 1"
#end
#ifdef (Zap_Channel_Samples)
  #if (Zap_Channel_Samples < 1)
    #error "zap.inc: Zap_Channel_Samples must be >= 1"
  #end
  #if (Zap_Channel_Samples < 5)
    #warning "zap.inc: Zap_Channel_Samples below 5 undersamples the channel's rim"
  #end
#end
// The confidence changes nothing seen: it only sets the thresholds for the
// extra samples that "samples N" (as many at most as at least) never takes.
// But POV-Ray works them out for every piece of every container as a
// scene places the bolt, one per sample, and near 1 they cost it a tenth
// of what they do at the default 0.9.
// finish: no light is computed where a ray crosses a container's wall
// (its pigment is clear anyway); without it every crossing traced every
// light's shadow rays.
#macro Zap_Container() hollow no_shadow pigment { rgbt 1 } finish { ambient 0 diffuse 0 specular 0 phong 0 } #end
#macro Zap_Channel_Media(Samples)
  method 2 intervals 2 samples #ifdef (Zap_Channel_Samples) Zap_Channel_Samples #else Samples #end
  jitter 0 confidence 0.999999999999
#end
#macro Zap_Glow_Media()
  method 2 intervals 1 samples Zap_Glow_Samples jitter 0 confidence 0.999999999999
#end

// Fog (README, "A bolt in fog"). POV-Ray dims the stretch of a ray
// between two surfaces by its fog as if all the stretch's light came from
// its far end, and a glow container is about six glow widths deep: in fog
// the glow comes out too dim. Declared before a bolt's include,
// Zap_Fog_Distance (the fog's distance, or 1 / the extinction of an
// absorbing atmosphere) and Zap_Fog_Camera (the camera's location) make
// the include cut every ray across its containers into stretches Step
// deep, and raise the channel and the glow by what such a stretch still
// loses on average. The cuts are the include's object Zap_Fog_Cuts, part
// of its Zap_Bolt (a pass of Zap_Glow or Zap_Channel alone adds it):
// shells about the camera, or with Zap_Fog_Direction (an orthographic
// camera's direction) slabs across it. Step is Zap_Fog_Distance /
// Zap_Fog_Fineness or a glow width (a third of the glow containers'
// radius), whichever is less. POV-Ray recurses once for every surface a
// ray crosses, and past about 150 crossed surfaces a ray crashed it: at
// most Zap_Fog_Most cuts are made, over the depth where the fog lets
// through more than 2% (4 fog distances).
#ifndef (Zap_Fog_Fineness) #declare Zap_Fog_Fineness = 40; #end
#ifndef (Zap_Fog_Most) #declare Zap_Fog_Most = 96; #end
#ifdef (Zap_Fog_Distance)
  #if (Zap_Fog_Distance <= 0) #error "zap.inc: Zap_Fog_Distance must be > 0" #end
  #ifndef (Zap_Fog_Camera) #error "zap.inc: Zap_Fog_Distance needs Zap_Fog_Camera, the camera's location" #end
#end
#if (Zap_Fog_Fineness < 1 | Zap_Fog_Most < 1) #error "zap.inc: Zap_Fog_Fineness and Zap_Fog_Most must be >= 1" #end

// <nearest, farthest, step>: the depths the box Lo-Hi spans, and the cuts'
// spacing there for a glow Pad deep.
#macro Zap_Fog_Span(Lo, Hi, Pad)
  #local Zap_N = 1e30; #local Zap_F = -1e30; #local Zap_I = 0; #local Zap_C = Zap_Fog_Camera;
  #local Zap_O = defined(Zap_Fog_Direction);
  #if (Zap_O) #local Zap_Dir = vnormalize(Zap_Fog_Direction); #else #local Zap_Dir = y; #end
  #while (Zap_I < 8)
    #local Zap_P = <(mod(Zap_I, 2) ? Hi.x : Lo.x), (mod(div(Zap_I, 2), 2) ? Hi.y : Lo.y), (Zap_I >= 4 ? Hi.z : Lo.z)>;
    // the distance the fog measures: along an orthographic camera's direction
    #local Zap_D = (Zap_O ? vdot(Zap_P - Zap_C, Zap_Dir) : vlength(Zap_P - Zap_C));
    #local Zap_N = min(Zap_N, Zap_D); #local Zap_F = max(Zap_F, Zap_D);
    #local Zap_I = Zap_I + 1;
  #end
  #if (!Zap_O)
    #local Zap_N = vlength(<min(max(Zap_C.x, Lo.x), Hi.x), min(max(Zap_C.y, Lo.y), Hi.y),
                            min(max(Zap_C.z, Lo.z), Hi.z)> - Zap_C);
  #end
  #local Zap_N = max(Zap_N, 0);
  #local Zap_F = max(min(Zap_F, Zap_N + 4 * Zap_Fog_Distance), Zap_N);
  <Zap_N, Zap_F, max(min(Zap_Fog_Distance / Zap_Fog_Fineness, Pad / 3), (Zap_F - Zap_N) / Zap_Fog_Most, 1e-3)>
#end

// The gain for a channel or glow in a bolt's box Lo-Hi whose glow reaches
// Pad from the channel (placed): containers of radius R about light that
// falls off as exp(-(r/W)^2). It is 1 / the mean transmittance from where
// the light is emitted to where its stretch ends: across a container, at
// the next cut or the container's far side, whichever comes first, for
// every distance from the axis and every place of the cuts; along one, at
// the next cut (Step / 2 on average). It takes the geometric mean of the
// two, so that at any angle between the light is off by at most half
// their difference: nothing once Step is below R. 1 without fog.
#macro Zap_Fog_Gain(Lo, Hi, Pad, W, R)
  #local Zap_G = 1;
  #ifdef (Zap_Fog_Distance)
    #local Zap_S = Zap_Fog_Span(Lo - Pad, Hi + Pad, Pad);
    #local Zap_S = Zap_S.z; #local Zap_D = Zap_Fog_Distance; #local Zap_K = R / W;
    #local Zap_Sum = 0; #local Zap_Kept = 0; #local Zap_I = 0;
    #while (Zap_I < 32)
      #local Zap_P = (Zap_I + 0.5) / 32 * Zap_K;
      #local Zap_H = sqrt(Zap_K * Zap_K - Zap_P * Zap_P);
      #local Zap_J = 0;
      #while (Zap_J < 64)
        // light T widths from the far side, cut Step apart anywhere
        #local Zap_T = (Zap_J + 0.5) / 64 * 2 * Zap_H;
        #local Zap_E = Zap_T * W;
        #local Zap_M = min(Zap_E, Zap_S);
        #local Zap_A = Zap_D / Zap_S * (1 - exp(-Zap_M / Zap_D)) + (1 - Zap_M / Zap_S) * exp(-Zap_E / Zap_D);
        #local Zap_Wt = exp(-Zap_P * Zap_P - (Zap_H - Zap_T) * (Zap_H - Zap_T)) * Zap_H;
        #local Zap_Sum = Zap_Sum + Zap_Wt; #local Zap_Kept = Zap_Kept + Zap_Wt * Zap_A;
        #local Zap_J = Zap_J + 1;
      #end
      #local Zap_I = Zap_I + 1;
    #end
    #local Zap_G = 1 / sqrt(Zap_Kept / Zap_Sum * Zap_D / Zap_S * (1 - exp(-Zap_S / Zap_D)));
  #end
  Zap_G
#end

// The cuts for a bolt in the box Lo-Hi (Pad as Zap_Fog_Gain's).
#macro Zap_Fog_Shells(Lo, Hi, Pad)
  #local Zap_L = Lo - Pad; #local Zap_U = Hi + Pad;
  #local Zap_V = Zap_Fog_Span(Zap_L, Zap_U, Pad);
  #local Zap_R = Zap_V.x;
  #ifdef (Zap_Fog_Direction)
    #local Zap_Dir = vnormalize(Zap_Fog_Direction);
    #local Zap_O = vdot(Zap_Fog_Camera, Zap_Dir);
  #end
  intersection {
    box { Zap_L, Zap_U }
    union {
      #while (Zap_R < Zap_V.y)
        #ifdef (Zap_Fog_Direction)
          intersection { plane { Zap_Dir, Zap_O + Zap_R + Zap_V.z } plane { -Zap_Dir, -(Zap_O + Zap_R) } }
        #else
          difference { sphere { Zap_Fog_Camera, Zap_R + Zap_V.z } sphere { Zap_Fog_Camera, max(Zap_R, 1e-3) } }
        #end
        #local Zap_R = Zap_R + 2 * Zap_V.z;
      #end
    }
    Zap_Container()
  }
#end

// Lights (README, "Lights"). A bolt include's P_Lights() calls this once per
// line light. POV-Ray puts an area light's N samples on its axis from end to
// end, each with 1/N of the light; the axis here is (N-1)/N of the segment,
// so the samples stand at the middles of N equal parts (the midpoint rule).
// Each sample shades on its own (area_illumination) and falls off as
// 2 / (1 + (d / Fade)^2), the paper's 1/d^2 made finite at the channel.
// The lights leave media alone unless Zap_Light_Media is on: the bolt's
// own media only emits, and scattering media in a scene would multiply
// the cost by the light count. Zap_Shadowless true makes the lights
// written next shadowless: for a surface nothing can shadow (a cloud base
// in a light_group of its own) they light it the same without the N
// shadow rays each.
// Input:  A, B     the line's ends, e.g. <0, 10, 0>, <1, 0, 0>
//         Colour   its whole light, e.g. rgb 0.3
//         Fade     fade_distance, e.g. 15
//         Spacing  the longest stretch one sample stands for, e.g. 3.84
#ifndef (Zap_Light_Media) #declare Zap_Light_Media = off; #end
#ifndef (Zap_Shadowless) #declare Zap_Shadowless = false; #end
#macro Zap_Line_Light(A, B, Colour, Fade, Spacing)
  #local Zap_N = max(2, ceil(vlength(B - A) / Spacing));
  #if (Zap_Light_Media & vlength(B - A) > 0)
  // POV-Ray 3.7 lights media from an area_illumination light unfaded
  // (a slab 2 units deep lit at 0.2 wherever it is): lighting media, the
  // line is its N samples as N faded point lights instead, which light
  // surfaces as the area light does
  #local Zap_I = 0;
  #while (Zap_I < Zap_N)
    light_source { A + (B - A) * (Zap_I + 0.5) / Zap_N, Colour / Zap_N
      fade_distance Fade fade_power 2
      media_interaction on
      #if (Zap_Shadowless) shadowless #end
    }
    #local Zap_I = Zap_I + 1;
  #end
  #else
  light_source { (A + B) / 2, Colour
    #if (vlength(B - A) > 0)
      area_light (B - A) * (Zap_N - 1) / Zap_N, <0, 0, 0>, Zap_N, 1
      area_illumination on
    #end
    fade_distance Fade fade_power 2
    media_interaction Zap_Light_Media
    #if (Zap_Shadowless) shadowless #end
  }
  #end
#end

// Placement (README, "Your own scene"): a scene may declare, before a
// bolt's include, P_Place = transform { ... } of rotations, translations
// and one scale for all axes (P the include's prefix). The include then
// places its bolt, skeleton, lights and exported points by it; its media's
// emission is divided by the scale, since a ray's path through a scaled
// container is that many times longer, and the lights' fade and spacing
// are multiplied by it. P_Start[] and P_End[] stay as zap wrote them.
// Input:  F  the placement as a function, e.g. function { transform { Zap_Place } }
// Output: the scale, or an #error for one that differs between axes
#macro Zap_Scale_Of(F)
  #local Zap_O = F(0, 0, 0);
  #local Zap_SX = vlength(F(1, 0, 0) - Zap_O);
  #local Zap_SY = vlength(F(0, 1, 0) - Zap_O);
  #local Zap_SZ = vlength(F(0, 0, 1) - Zap_O);
  #if (abs(Zap_SX - Zap_SY) > 1e-9 * Zap_SX | abs(Zap_SX - Zap_SZ) > 1e-9 * Zap_SX)
    #error "zap: a bolt's placement must scale every axis alike"
  #end
  Zap_SX
#end
// The box of the corners of Lo-Hi placed by the function F, Lo or Hi side.
#macro Zap_Place_Corner(Lo, Hi, F, Top)
  #local Zap_B = F(Lo.x, Lo.y, Lo.z);
  #local Zap_I = 1;
  #while (Zap_I < 8)
    #local Zap_P = F(select(mod(Zap_I, 2) - 0.5, Lo.x, Hi.x), select(mod(div(Zap_I, 2), 2) - 0.5, Lo.y, Hi.y),
                     select(div(Zap_I, 4) - 0.5, Lo.z, Hi.z));
    #local Zap_B = (Top ? <max(Zap_B.x, Zap_P.x), max(Zap_B.y, Zap_P.y), max(Zap_B.z, Zap_P.z)>
                        : <min(Zap_B.x, Zap_P.x), min(Zap_B.y, Zap_P.y), min(Zap_B.z, Zap_P.z)>);
    #local Zap_I = Zap_I + 1;
  #end
  Zap_B
#end

// Compositing (README, "Your own scene"): true, a scene renders its bolt
// alone over a transparent background, a layer to add over a photograph
// (make FORMAT=exr declares it; scenes/default.pov and zap new's scenes
// leave out everything else when it is).
#ifndef (Zap_Bolt_Only) #declare Zap_Bolt_Only = false; #end

// Animation (README, "Animation"). Zap_Frame is the frame being rendered:
// make passes Declare=Zap_Frame=N; in POV-Ray's own animation loop
// (+KFI/+KFF, the scenes' .ini files) it is frame_number; in a still, 0.
// Zap_Include("light") then includes light.inc in a still and frame N's
// light-NNN.inc (from zap bolt --frame N) in an animation. make anim
// names the frames' includes after the spec, so Name is the spec's name
// without ".zap" (light.zap: "light").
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

// A glow drawn for one camera: declare Zap_Glow_Camera (its location)
// before a model's include, and Zap_Glow_Direction too for an orthographic
// camera. Each positive primitive then has a shell about its reach (the
// ellipsoid itself, or a sphere), whose pigment computes eq. (5)-(6) for
// the camera's ray through the point shaded: only the primitive with the
// ray's largest v lights its shell, half at each of its two crossings, and
// the surface adds what its crossings have not (gen/glow.c writes them).
// c F at a point (Zap_Field_*), and at the point of the ray o + t d
// (t >= 0, d a unit vector) closest to the primitive, as zap render
// takes it (Zap_Ray_*).
// Input:  the point (x, y, z), or the ray o (ox, oy, oz), d (a, b, c);
//         then a sphere's centre, 1/R^2 and strength; an ellipsoid's point
//         (or o and d) in its own unit-ball space and strength; a
//         cylinder's start, end - start, 1/R^2 and strength
#declare Zap_Norm2 = function(qx, qy, qz) { qx * qx + qy * qy + qz * qz }
#declare Zap_Falloff = function(r2, s) { s * pow(max(0, 1 - r2), 2) }
#declare Zap_Field_Sphere = function(x, y, z, cx, cy, cz, iR2, s) {
  Zap_Falloff(Zap_Norm2(x - cx, y - cy, z - cz) * iR2, s)
}
#declare Zap_Field_Ellipsoid = function(qx, qy, qz, s) { Zap_Falloff(Zap_Norm2(qx, qy, qz), s) }
#declare Zap_Ray_Sphere = function(ox, oy, oz, a, b, c, cx, cy, cz, iR2, s) {
  Zap_Falloff((Zap_Norm2(cx - ox, cy - oy, cz - oz)
               - pow(max(0, (cx - ox) * a + (cy - oy) * b + (cz - oz) * c), 2)) * iR2, s)
}
#declare Zap_Ray_Ellipsoid = function(lx, ly, lz, ex, ey, ez, s) {
  Zap_Falloff(Zap_Norm2(lx, ly, lz) - pow(max(0, -(lx * ex + ly * ey + lz * ez)), 2) / Zap_Norm2(ex, ey, ez), s)
}
// the cylinder: the distance^2 from q to the segment from 0 to e; the
// ray's t closest to the segment (B = d.e, C = d.r, E = e.e, F = e.r,
// r = o - start, as zap render's model.c takes it)
#declare Zap_Seg_D2u = function(qx, qy, qz, ex, ey, ez, U) {
  Zap_Norm2(qx - U * ex, qy - U * ey, qz - U * ez)
}
#declare Zap_Seg_D2 = function(qx, qy, qz, ex, ey, ez) {
  Zap_Seg_D2u(qx, qy, qz, ex, ey, ez, min(1, max(0, (qx * ex + qy * ey + qz * ez) / Zap_Norm2(ex, ey, ez))))
}
#declare Zap_Field_Cylinder = function(x, y, z, sx, sy, sz, ex, ey, ez, iR2, s) {
  Zap_Falloff(Zap_Seg_D2(x - sx, y - sy, z - sz, ex, ey, ez) * iR2, s)
}
#declare Zap_Ray_Cyl_T1 = function(B, C, E, F, T) {
  select(B * T + F, max(0, -C), select(B * T + F - E, T, T, max(0, B - C)))
}
#declare Zap_Ray_Cyl_T = function(B, C, E, F) {
  Zap_Ray_Cyl_T1(B, C, E, F, max(0, select(E - B * B - 1e-12 * E, 0, 0, (B * F - C * E) / (E - B * B))))
}
#declare Zap_Ray_Cyl_V = function(rx, ry, rz, a, b, c, ex, ey, ez, iR2, s, T) {
  Zap_Falloff(Zap_Seg_D2(rx + T * a, ry + T * b, rz + T * c, ex, ey, ez) * iR2, s)
}
#declare Zap_Ray_Cylinder = function(ox, oy, oz, a, b, c, sx, sy, sz, ex, ey, ez, iR2, s) {
  Zap_Ray_Cyl_V(ox - sx, oy - sy, oz - sz, a, b, c, ex, ey, ez, iR2, s,
    Zap_Ray_Cyl_T(a * ex + b * ey + c * ez, a * (ox - sx) + b * (oy - sy) + c * (oz - sz),
                  Zap_Norm2(ex, ey, ez), ex * (ox - sx) + ey * (oy - sy) + ez * (oz - sz)))
}
// The largest v and its primitive I in one number, to take the max of:
// v to 1e-7, then 16383 - I, so that a tie goes to the first primitive.
#declare Zap_Key = function(v, I) { floor(v * 1e7) * 16384 + 16383 - I }
#declare Zap_Key_V = function(K) { max(0, floor(K / 16384) / 1e7) }
#declare Zap_Key_I = function(K) { 16383 - (K - floor(K / 16384) * 16384) }
// primitive I's shell: v' / k times its share of a crossing, if I has
// the largest v
#declare Zap_Key_Shell = function(K, I, Share, k) {
  min(0.999999, min(Zap_Key_V(K), k) / k * Share * select(abs(Zap_Key_I(K) - I) - 0.5, 1, 0))
}
// A shell's chord along the ray: the t of its middle and its half-length
// (sphere C, radius^2 R2); a crossing at t is before the surface's tP and
// there (Fv, F at the crossing, under Clip, where shells are clipped off)
#declare Zap_Chord_T = function(ox, oy, oz, a, b, c, cx, cy, cz) { (cx - ox) * a + (cy - oy) * b + (cz - oz) * c }
#declare Zap_Chord_H = function(ox, oy, oz, a, b, c, cx, cy, cz, R2) {
  sqrt(max(0, R2 - Zap_Norm2(cx - ox, cy - oy, cz - oz) + pow(Zap_Chord_T(ox, oy, oz, a, b, c, cx, cy, cz), 2)))
}
// the same in an ellipsoid's unit-ball space: o and d there, l and e
#declare Zap_Chord_T_Local = function(lx, ly, lz, ex, ey, ez) { -(lx * ex + ly * ey + lz * ez) / Zap_Norm2(ex, ey, ez) }
#declare Zap_Chord_H_Local = function(lx, ly, lz, ex, ey, ez, R2) {
  sqrt(max(0, R2 - Zap_Norm2(lx, ly, lz) + pow(lx * ex + ly * ey + lz * ez, 2) / Zap_Norm2(ex, ey, ez)) / Zap_Norm2(ex, ey, ez))
}
#declare Zap_Crossed = function(T, tP, Fv, Clip) { select(T, 0, select(T - tP, select(Fv - Clip, 1, 0), 0)) }
// A shell's (or the surface's) texture, as Zap_Shell_Texture's.
// Input:  Value   a function of (x, y, z) in [0, 1): the share of Colour
//         Colour  the light at Value 1, e.g. m k
#macro Zap_Camera_Glow_Texture(Value, Colour)
  texture {
    pigment { function { Value(x, y, z) }
      color_map { [0 rgbt <0, 0, 0, Zap_Shell_Transmit>] [1 rgbt <1, 1, 1, Zap_Shell_Transmit>] } }
    finish { emission Colour / (1 - Zap_Shell_Transmit) ambient 0 diffuse 0 specular 0 phong 0 }
  }
#end

// Camera that frames a bolt's bounding box from the front (looking along +z),
// with a margin.
// Input:  Lo, Hi     the box, e.g. Zap_Min, Zap_Max
//         Aspect     image width / height, e.g. image_width/image_height
//         Margin     fraction added on every side, e.g. 0.08
// Output: a perspective camera of 30 degrees
#macro Zap_Frame_Camera(Lo, Hi, Aspect, Margin)
  Zap_Frame_Camera_Up(Lo, Hi, y, Aspect, Margin)
#end

// The same for a scene whose up is Up: the camera is turned as zap turns
// the bolt, y to Up by the shortest rotation (gen/up.c), so it looks
// along that turn of +z, and frames the box's extent along the turned
// axes (zap bolt --frame-view's camera). It gives direction, right and up,
// not look_at: look_at would mirror a camera whose up is along +z.
// Input:  Lo, Hi, Aspect, Margin  as Zap_Frame_Camera's
//         Up  the scene's up, e.g. Zap_Up
// Output: a perspective camera of 30 degrees
#macro Zap_Frame_Camera_Up(Lo, Hi, Up, Aspect, Margin)
  #if (Aspect <= 0) #error "Zap_Frame_Camera: Aspect must be > 0" #end
  #if (vlength(Up) = 0) #error "Zap_Frame_Camera_Up: Up must not be 0" #end
  #local Zap_U = vnormalize(Up);
  #if (Zap_U.x = 0 & Zap_U.z = 0 & Zap_U.y > 0)
    #local Zap_X = x; #local Zap_Z = z;
  #elseif (Zap_U.y <= -1)
    #local Zap_X = x; #local Zap_Z = -z;
  #else
    #local Zap_K = (Zap_U.y >= 0 ? 1 / (1 + Zap_U.y) : (1 - Zap_U.y) / (Zap_U.x * Zap_U.x + Zap_U.z * Zap_U.z));
    #local Zap_X = <1 - Zap_U.x * Zap_U.x * Zap_K, -Zap_U.x, -Zap_U.x * Zap_U.z * Zap_K>;
    #local Zap_Z = <-Zap_U.x * Zap_U.z * Zap_K, -Zap_U.z, 1 - Zap_U.z * Zap_U.z * Zap_K>;
  #end
  #local Zap_C = (Lo + Hi) / 2;
  #local Zap_S = (Hi - Lo) * (1 + 2 * Margin);
  #local Zap_SX = abs(Zap_X.x) * Zap_S.x + abs(Zap_X.y) * Zap_S.y + abs(Zap_X.z) * Zap_S.z;
  #local Zap_SY = abs(Zap_U.x) * Zap_S.x + abs(Zap_U.y) * Zap_S.y + abs(Zap_U.z) * Zap_S.z;
  #local Zap_SZ = abs(Zap_Z.x) * Zap_S.x + abs(Zap_Z.y) * Zap_S.y + abs(Zap_Z.z) * Zap_S.z;
  #local Zap_H = max(Zap_SY, Zap_SX / Aspect, 1e-6);
  #local Zap_D = Zap_H / 2 / tan(radians(15)) * 1.0;
  camera {
    perspective
    location Zap_C - Zap_Z * (Zap_D + Zap_SZ / 2)
    direction Zap_Z
    right Zap_X * Aspect
    up Zap_U
    angle degrees(2 * atan(tan(radians(15)) * Aspect))
  }
#end

// A cloud base (README, "The look"): the underside of a cloud at height
// Base, an opaque plane that hides the bolt above it and that the bolt's
// lights light like any surface, glowing from inside around the point
// above Seed, out to about Size, in Colour times the flash's intensity.
// It casts no shadow: the channel inside the cloud lights what is below,
// and the base itself from above, as a cloud is lit from within.
// Put the seed point a little above Base, so the bolt comes out of it.
// Input:  Base    the cloud base's height, e.g. Zap_Start[0].y - 80
//         Seed    where the leader starts, e.g. Zap_Start[0]
//         Size    the glow's radius and the texture's scale, e.g. 240
//         Colour  the inside glow at its centre, e.g. <0.35, 0.35, 0.6>
//         Flash   its intensity, e.g. Zap_Main_Intensity
#macro Zap_Cloud_Base(Base, Seed, Size, Colour, Flash)
  #local Zap_C = Colour * Flash;
  plane { -y, -Base
    texture {
      pigment { bozo turbulence 0.7 octaves 6 omega 0.55 lambda 2.2
        color_map { [0 rgb 0.04] [0.5 rgb 0.12] [1 rgb 0.3] } scale Size * 0.5 }
      normal { wrinkles 0.6 scale Size * 0.3 }
      finish { ambient 0 emission 0 diffuse 0.9 }
    }
    // the glow: opaque at the centre, clear from Size out
    texture {
      pigment { spherical color_map { [0 rgbt <0, 0, 0, 1>] [0.5 rgbt <Zap_C.x / 2, Zap_C.y / 2, Zap_C.z / 2, 0.85>]
        [1 rgbt <Zap_C.x, Zap_C.y, Zap_C.z, 0>] } scale Size translate <Seed.x, Base, Seed.z> }
      finish { ambient 0 emission 1 diffuse 0 }
    }
    no_shadow
    // lit from behind too: the channel inside the cloud, above its base,
    // lights it from within (an intracloud flash is seen only so)
    double_illuminate
  }
#end

#version Zap_Inc_Temp;
#end
