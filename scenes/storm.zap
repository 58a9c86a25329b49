-- make anim SCENE=storm (scenes/storm.pov): a storm of ten seconds, its
-- flashes a Poisson process of 0.9 a second (seed 8 gives ten, of every
-- kind) over a box 600 wide and 500 deep, the cloud base 150 up; each
-- flash the photographic defaults (no spec = "..."), at most 32 line
-- lights a frame in all (README, "Storms"); 8 m a unit, so the cloud base
-- stands 1.2 km up and the thunder comes 7 to 20 s after each flash.
STORM(
  seed = 8,
  duration = 10,
  rate = 0.9,
  box_min = POINT{-300, 0, 200},
  box_max = POINT{300, 150, 700},
  cloud_to_ground = 1,
  ground_to_cloud = 0.3,
  cloud_to_cloud = 0.6,
  cloud_to_air = 0.4,
  intracloud = 0.5,
  lights = 32,
  metres_per_unit = 8,
)
