// File: sunset.pov
// Description: Debian's povray-examples advanced/sunsethf.pov, islands of
//   a height_field in a sunset sea, with a bolt grown onto them
//   (tests/run.sh): the scene is included as it is (+L its folder), then
//   the bolt and its lights.
#version 3.7;
#include "advanced/sunsethf.pov"
#include "zap.inc"
#include "sunset.inc"
object { Zap_Bolt }
Zap_Lights()
