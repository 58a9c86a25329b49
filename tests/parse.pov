// make bench: POV-Ray's parse time for a generated include, skeleton included.
#version 3.7;
#include "bolt.inc"
camera { location <0, 0, -10> look_at 0 }
object { Zap_Skeleton }
