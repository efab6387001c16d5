format: visaccess/scene-1
# Pins: the sideways clearance (paper IX) decides between two samples. The centre sample,
# tried first, is free but has only 5.5 mm of room beside a post; min_clearance 10 mm
# rejects it, and the next sample tried (1), with 14.8 mm, is chosen.
#
# Geometry (world, metres). Block x in [-0.10, 0.10], |y| <= 0.03, z in [0, 0.12] on a
# table (slim_block); samples on its top ridge at x = -0.08, -0.04, 0, 0.04, 0.08, tried
# 2, 1, 3, 0, 4. From the top the gripper's x is world y and its y is world x: fingers at
# |y| in [0.045, 0.055], x in [xs - 0.01, xs + 0.01], tips at z = 0.06; the palm covers
# |y| <= 0.065, x in [xs - 0.02, xs + 0.02], z in [0.12, 0.15]. Grown by c, each part is
# c wider on both sides along world x and y. Pixel centres (1 mm) lie at odd half
# millimetres; clearances are bisected in steps of 0.05 / 64 = 0.78125 mm.
# Post: x in [-0.015, 0.015], y in [0.06, 0.08], z in [0, 0.10] (1 cm below the palm).
# - Sample 2 (x = 0): at c = 0 the +y finger (y <= 0.055) is 5 mm short of the post:
#   free. Grown, its tip covers the pixel centres at y = 0.0605 (over the post, whose top
#   is 4 cm in front of it) once 0.055 + c > 0.0605: clearance 7 x 0.78125 = 5.47 mm.
# - Samples 1 and 3 (x = -+0.04): the fingers' inner faces (|y| = 0.045 - c) come over
#   the block's top (pixel centres |y| <= 0.0295) once c > 0.0155, and the post's edge
#   (pixel centres |x| <= 0.0145) at the same growth: clearance 19 x 0.78125 = 14.84 mm.
#   Samples 0 and 4 meet only the block: the same 14.84 mm.
# The palm's bottom lies on the block's top (a contact) and above the post.
name: clearance_decides
workspace:
  min: [-0.20, -0.20, -0.02]
  max: [ 0.20,  0.20,  0.30]
analysis:
  resolution: 0.001
  clearance: true
  min_clearance: 0.01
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
    box: {size: [0.03, 0.02, 0.10]}
    pose: {position: [0, 0.07, 0.05]}
expect:
  accessible: true
  direction: "-z"
  sample_index: 1
  clearance: [0.01484, 0.01485]  # 19 steps of 0.78125 mm, worked out above: to a step
  retrievable: {"-z": true}
