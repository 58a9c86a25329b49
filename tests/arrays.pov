// POV-Ray reads a generated include back: the arrays agree in size, every
// segment starts where its parent ends, the main channel ends on the ground.
#version 3.7;
#include "light.inc"
#if (dimension_size(Zap_Start, 1) != Zap_Count | dimension_size(Zap_Age, 1) != Zap_Count)
  #error "array sizes differ from Zap_Count"
#end
#declare Last_Main = -1;
#for (I, 0, Zap_Count - 1)
  #if (Zap_Level[I] = 0) #declare Last_Main = I; #end
  #if (Zap_Parent[I] >= 0)
    #if (vlength(Zap_Start[I] - Zap_End[Zap_Parent[I]]) > 1e-6)
      #error concat("segment ", str(I, 0, 0), " does not start at its parent's end")
    #end
  #end
#end
#if (abs(Zap_End[Last_Main].y - Zap_Ground) > 1e-9)
  #error "the main channel does not end on the ground"
#end
#debug "arrays agree\n"
camera { location -z look_at 0 }
