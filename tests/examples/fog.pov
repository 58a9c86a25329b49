// File: fog.pov
// Description: Debian's povray-examples interior/fog_std.pov, three
//   spheres over a checkered plane in green fog, with a bolt dropped in
//   (tests/run.sh): the scene is included as it is, then the bolt and its
//   lights, which light the plane and the spheres through the fog. The
//   include is told the fog's distance and the camera's location.
#version 3.7;
#include "interior/fog_std.pov"
#include "zap.inc"
// the scene's fog and camera, for the glow's cuts (README, "A bolt in fog")
#declare Zap_Fog_Distance = 150;
#declare Zap_Fog_Camera = <0, 20, -100>;
#include "fog.inc"
object { Zap_Bolt }
Zap_Lights()
