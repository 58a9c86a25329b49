// File: landscape.pov
// Description: Debian's povray-examples advanced/landscape.pov, a z-up
//   terrain at noon, with a bolt dropped in (tests/run.sh): the scene is
//   included as it is (+L its folder), then the bolt and its lights.
#version 3.7;
#include "advanced/landscape.pov"
#include "zap.inc"
#include "landscape.inc"
object { Zap_Bolt }
Zap_Lights()
