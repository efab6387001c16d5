format: visaccess/scene-1
# Pins: gripper visibility per sample, and the centre contact order's fallback. The block
# is retrievable from the top, but a low post beside it stops the +y finger at the
# centre sample (2) and at the next sample tried (1); sample 3 is free, so it is chosen.
#
# Geometry (world, metres). Block x in [-0.10, 0.10], y in [-0.03, 0.03], z in [0, 0.12];
# samples on its top ridge at x = -0.08, -0.04, 0, 0.04, 0.08, tried 2, 1, 3, 0, 4.
# From the top the gripper's x is world y and its y is world x: the fingers are at
# |y| in [0.045, 0.055], x in [xs - 0.01, xs + 0.01], reaching down to z = 0.06; the palm
# covers x in [xs - 0.02, xs + 0.02], |y| <= 0.065, z in [0.12, 0.15].
# Post: x in [-0.05, 0.012], y in [0.04, 0.06], z in [0, 0.09].
# - Retrievable: the post lies 1 cm outside the block's footprint (y >= 0.04 > 0.03).
# - Sample 2 (x = 0): finger x in [-0.01, 0.01] is over the post, whose top (z = 0.09)
#   is 3 cm in front of the finger tip (z = 0.06): blocked.
# - Sample 1 (x = -0.04): finger x in [-0.05, -0.03], over the post: blocked.
# - Sample 3 (x = 0.04): palm x >= 0.02, 8 mm clear of the post's end (x = 0.012): free.
name: gripper_blocked_center
workspace:
  min: [-0.20, -0.20, -0.02]
  max: [ 0.20,  0.20,  0.30]
analysis:
  resolution: 0.001
gripper: grippers/small_parallel.yaml
target: block
objects:
  - id: block
    model: objects/slim_block.yaml
    pose: {position: [0, 0, 0.06]}
planes:
  - id: table
    polygon: [[-0.25, -0.25, 0], [0.25, -0.25, 0], [0.25, 0.25, 0], [-0.25, 0.25, 0]]
obstacles:
  - id: post
    box: {size: [0.062, 0.02, 0.09]}
    pose: {position: [-0.019, 0.05, 0.045]}
expect:
  accessible: true
  direction: "-z"
  sample_index: 3
  retrievable: {"-z": true}
  occluded_samples: {"-z": 0}
  # Samples 2 and 1: the +y finger's 10 x 20 mm tip (20 x 10 pixels at 1 mm) wholly over the
  # post's top; sample 3 clear of it.
  gripper_occluded_samples: {"-z": {2: 200, 1: 200, 3: 0}}
