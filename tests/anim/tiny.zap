-- A six-frame strike for the animation test through make (tests/run.sh):
-- the small golden bolt, the leader at ground zero at frame 2, and strokes
-- 2 frames apart (0.06 s x 2 x 30 fps is 4 frames; 0.03 s makes 2).
LIGHTNING(
  POINT{0, 3, 0}, 42, 0,
  VECTOR{0.05, 0.05, 0.08}, VECTOR{0.7, 1.0, 0.7}, VECTOR{10, 10, 4},
  COLOUR{0.01, 0.005, 0.007}, 0.5,
  NORMAL{0.279, 0.1}, UNIFORM{0.2, 0.4}, DISC_UNIFORM{2, 4},
  UNIFORM{0.18, 0.75}, UNIFORM{0.45, 0.6}, 0.3,
  max_depth = 2,
  frames = 6,
  leader_frames = 2,
  stroke_interval = 0.03,
  strokes = 2,
)
