// make bench: POV-Ray's parse time for a generated include, and with
// Declare=Bolt=1 for a scene that also places the bolt in it, as a scene
// that shows it does.
#version 3.7;
#include "bolt.inc"
camera { location <0, 0, -10> look_at 0 }
#ifndef (Bolt) #declare Bolt = 0; #end
#if (Bolt) object { Zap_Bolt } #end
