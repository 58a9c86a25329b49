// File: tests/bench/still.pov
// Description: make bench's still: bolt.inc through camera.inc (zap render's
//   --pov-camera) as zap draws it and as a POV-Ray user would by hand.
//   Kind 0: zap's channel and glow (the default still); 1: zap's channel
//   alone; 4, (a): one emission-media capsule per segment with POV-Ray's
//   default media settings, holding one medium per colour c with that
//   colour's w, n and m: its density exp(-(d/w)^n) of the distance d to
//   the segment, its emission m l / (w A) in colour c alone, A =
//   2 Gamma(1 + 1/n) the density's integral across, so that a ray through
//   the axis sees m l per segment as eq. (1) does; 2, (a1): the same with
//   one medium for all three colours, the green channel's w and n (10 for
//   Figure 4); 3, (b): opaque capsules with an emission finish of
//   m l (1 + w A / L), what eq. (1) sums to across a long straight
//   channel of segments L long, with the green channel's w and n.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "bolt.inc"
#include "camera.inc"
#ifndef (Kind) #declare Kind = 0; #end
background { rgb 0 }

// A: the integral of exp(-|s|^n) over s, 2 Gamma(1 + 1/n), by the midpoint rule
#declare Naive_N = Zap_N.y;
#declare Naive_Across = 0;
#for (K, 0, 999) #declare Naive_Across = Naive_Across + 2 * exp(-pow((K + 0.5) / 500, Naive_N)) / 500; #end

#switch (Kind)
#case (0) object { Zap_Bolt } #break
#case (1) object { Zap_Channel } #break
#case (2)
  union {
    #for (I, 0, Zap_Count - 1)
      #local A = Zap_Start[I];
      #local D = Zap_End[I] - A;
      #local W = Zap_W[I].y;
      #local L2 = max(vdot(D, D), 1e-12);
      // functions take floats, not vectors' components
      #local Ax = A.x; #local Ay = A.y; #local Az = A.z;
      #local Dx = D.x; #local Dy = D.y; #local Dz = D.z;
      // the start is covered by the parent's end sphere (coincident
      // spheres would drop one container's media)
      merge { cylinder { A, A + D, 1.25 * W } sphere { A + D, 1.25 * W }
        hollow no_shadow pigment { rgbt 1 }
        interior { media {
          emission Zap_M * Zap_Life[I] / (W * Naive_Across)
          density { function {
            min(exp(-pow(sqrt(
              pow(x - Ax - min(max(((x - Ax) * Dx + (y - Ay) * Dy + (z - Az) * Dz) / L2, 0), 1) * Dx, 2) +
              pow(y - Ay - min(max(((x - Ax) * Dx + (y - Ay) * Dy + (z - Az) * Dz) / L2, 0), 1) * Dy, 2) +
              pow(z - Az - min(max(((x - Ax) * Dx + (y - Ay) * Dy + (z - Az) * Dz) / L2, 0), 1) * Dz, 2)
            ) / W, Naive_N)), 0.9999)
          } }
        } }
      }
    #end
  }
#break
#case (4)
  // (a) as the spec draws it: each colour its own w, n and m, one
  // emission medium per colour in each segment's container
  #declare Naive_A = <0, 0, 0>;
  #for (C, 0, 2)
    #local N = Zap_N.x * (C = 0) + Zap_N.y * (C = 1) + Zap_N.z * (C = 2);
    #local S = 0;
    #for (K, 0, 999) #local S = S + 2 * exp(-pow((K + 0.5) / 500, N)) / 500; #end
    #declare Naive_A = Naive_A + S * <(C = 0), (C = 1), (C = 2)>;
  #end
  union {
    #for (I, 0, Zap_Count - 1)
      #local A = Zap_Start[I];
      #local D = Zap_End[I] - A;
      #local L2 = max(vdot(D, D), 1e-12);
      #local Ax = A.x; #local Ay = A.y; #local Az = A.z;
      #local Dx = D.x; #local Dy = D.y; #local Dz = D.z;
      // out to where the widest profile is 1e-4
      #local R = max(Zap_W[I].x * pow(ln(1e4), 1 / Zap_N.x), Zap_W[I].y * pow(ln(1e4), 1 / Zap_N.y),
                     Zap_W[I].z * pow(ln(1e4), 1 / Zap_N.z));
      merge { cylinder { A, A + D, R } sphere { A + D, R }
        hollow no_shadow pigment { rgbt 1 }
        interior {
          #for (C, 0, 2)
            #local E = <(C = 0), (C = 1), (C = 2)>;
            #local W = vdot(Zap_W[I], E);
            #local N = vdot(Zap_N, E);
            media {
              emission E * vdot(Zap_M, E) * Zap_Life[I] / (W * vdot(Naive_A, E))
              density { function {
                min(exp(-pow(sqrt(
                  pow(x - Ax - min(max(((x - Ax) * Dx + (y - Ay) * Dy + (z - Az) * Dz) / L2, 0), 1) * Dx, 2) +
                  pow(y - Ay - min(max(((x - Ax) * Dx + (y - Ay) * Dy + (z - Az) * Dz) / L2, 0), 1) * Dy, 2) +
                  pow(z - Az - min(max(((x - Ax) * Dx + (y - Ay) * Dy + (z - Az) * Dz) / L2, 0), 1) * Dz, 2)
                ) / W, N)), 0.9999)
              } }
            }
          #end
        }
      }
    #end
  }
#break
#case (3)
  union {
    #for (I, 0, Zap_Count - 1)
      #local W = Zap_W[I].y;
      #local L = max(vlength(Zap_End[I] - Zap_Start[I]), 1e-6);
      merge { cylinder { Zap_Start[I], Zap_End[I], W } sphere { Zap_End[I], W }
        pigment { rgb Zap_M * Zap_Life[I] * (1 + W * Naive_Across / L) }
        finish { emission 1 diffuse 0 ambient 0 } no_shadow }
    #end
  }
#break
#end
