// The bolt against the terrain it was grown on (tests/run.sh): POV-Ray's
// own height_field, the same PNG and transform as tests/terrain/*.zap,
// traced straight down over each segment's ends and three points between.
// Prints "terrain: B below, main end off by D, range R": B points lower
// than the surface by more than 1e-6 of the field's height range R, D the
// main channel's end's distance from the surface over the range.
#version 3.7;
global_settings { assumed_gamma 1 }
#include "bolt.inc"
// Declare=Zup=1: the scene is z-up, the terrain turned by rotate x * 90
#ifndef (Zup) #declare Zup = 0; #end
#declare Up = (Zup ? z : y);
// Declare=Hill=16 or 8: tests/spec/hill.png (16-bit grey) or its 8-bit
// copy hill8.png, placed as tests/spec/terrain-valid.zap places it
#ifndef (Hill) #declare Hill = 0; #end
#switch (Hill)
  #case (0)
    #declare Terrain = height_field { png "fract003.png"
      scale <640, 128, 400> translate <-320, -40, -200> rotate <0, 10, 0>
      #if (Zup) rotate x * 90 #end }
  #break
  #else
    #declare Terrain = height_field { png #if (Hill = 8) "hill8.png" #else "hill.png" #end
      scale <4, 2, 4> translate <-2, 0, -2> }
#end
#declare Range = vdot(max_extent(Terrain) - min_extent(Terrain), Up);
#declare Tol = 1e-6 * Range;
#macro Height_Off(P)
  #local N = <0, 0, 0>;
  #local H = trace(Terrain, P + Up * 1000, -Up, N);
  #if (vlength(N) > 0) #local D = vdot(P - H, Up); #else #local D = 1e9; #end
  D
#end
#declare Below = 0;
#declare Main_End = -1;
#declare I = 0;
#while (I < Zap_Count)
  #declare K = 0;
  #while (K <= 4)
    #if (Height_Off(Zap_Start[I] + (Zap_End[I] - Zap_Start[I]) * K / 4) < -Tol)
      #declare Below = Below + 1;
    #end
    #declare K = K + 1;
  #end
  #if (Zap_Level[I] = 0) #declare Main_End = I; #end
  #declare I = I + 1;
#end
#declare Off = abs(Height_Off(Zap_End[Main_End])) / Range;
#debug concat("terrain: ", str(Below, 0, 0), " below, main end off by ", str(Off, 0, 12),
  ", range ", str(Range, 0, 3), "\n")
camera { location <0, 0, -1> look_at 0 }
