// File: fog.pov
// Description: Debian's povray-examples interior/fog_std.pov, three
//   spheres over a checkered plane in green fog, with a bolt dropped in
//   (tests/run.sh): the scene is included as it is, then the bolt and its
//   lights, which light the plane and the spheres through the fog.
#version 3.7;
#include "interior/fog_std.pov"
#include "zap.inc"
#include "fog.inc"
object { Zap_Bolt }
Zap_Lights()
