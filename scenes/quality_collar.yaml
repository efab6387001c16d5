format: visaccess/scene-1
# Pins: a collar that lets the fingers in only part way: accessible only with quality.
# (quality_collar_off.yaml is the same scene without it: nothing accessible.)
#
# Geometry (world, metres). Block |x|, |y| <= 0.03, z in [0, 0.12] on a table (tie_block:
# "+x" and "-x" at priority 1, then "-z"). A square collar around it, z in [0, 0.08],
# outer edge 0.16, inner hole 0.07 (5 mm around the block): walls at |y| in
# [0.035, 0.08] (x in [-0.08, 0.08]) and at |x| in [0.035, 0.08] (|y| <= 0.035).
# - "+x", "-x": the collar's walls stand in the block's way out sideways: not retrievable.
# - "-z" (from the top, contact (0, 0, 0.12), D = 0.12): retrievable through the hole. The
#   fingers (|y| in [0.045, 0.055]) come down on the collar's y walls: at the contact point
#   their tips (z = 0.06) are 2 cm into the collar, blocked. Free from a stand-off s with
#   0.06 + s >= 0.08 - 0.0005, s >= 19.5 mm; bisected in steps of 0.06 / 64 = 0.9375 mm the
#   first free one is 21 x 0.9375 = 19.6875 mm: overlap (0.06 - 0.0196875) / 0.06 = 67.2 %.
name: quality_collar
workspace:
  min: [-0.15, -0.15, -0.02]
  max: [ 0.15,  0.15,  0.25]
analysis:
  resolution: 0.001
  quality: true
gripper: grippers/small_parallel.yaml
target: block
objects:
  - id: block
    model: objects/tie_block.yaml
    pose: {position: [0, 0, 0.06]}
planes:
  - id: table
    polygon: [[-0.2, -0.2, 0], [0.2, -0.2, 0], [0.2, 0.2, 0], [-0.2, 0.2, 0]]
obstacles:
  - box: {size: [0.16, 0.045, 0.08]}
    pose: {position: [0, 0.0575, 0.04]}
  - box: {size: [0.16, 0.045, 0.08]}
    pose: {position: [0, -0.0575, 0.04]}
  - box: {size: [0.045, 0.07, 0.08]}
    pose: {position: [0.0575, 0, 0.04]}
  - box: {size: [0.045, 0.07, 0.08]}
    pose: {position: [-0.0575, 0, 0.04]}
expect:
  accessible: true
  direction: "-z"
  sample_index: 0
  overlap: [0.66, 0.68]
  retrievable: {"+x": false, "-x": false, "-z": true}
