format: visaccess/scene-1
# Pins: contact_order: top (paper VII-C's heuristic) tries the highest sample first.
# Every sample is free here, so the first tried is chosen: the top one (index 4), where
# `center` would choose index 2 and `listed` index 0 (contact_order_listed.yaml).
#
# Geometry (world, metres). Tall block |x|, |y| <= 0.03, z in [0, 0.20] alone on a table,
# gripped from +x at (0.03, 0, z_k), z_k = 0.03 + 0.035 k for k = 0..4 (bottom to top).
# At each sample the fingers (|y| in [0.045, 0.055], z_k +- 0.01) pass beside the block
# and the palm (x in [0.03, 0.06], z_k +- 0.02) stays inside z in [0.01, 0.19]:
# every sample is accessible.
name: contact_order_top
workspace:
  min: [-0.15, -0.15, -0.02]
  max: [ 0.15,  0.15,  0.25]
analysis:
  resolution: 0.001
  contact_order: top
gripper: grippers/small_parallel.yaml
target: block
objects:
  - id: block
    model: objects/tall_block.yaml
    pose: {position: [0, 0, 0.10]}
planes:
  - id: table
    polygon: [[-0.2, -0.2, 0], [0.2, -0.2, 0], [0.2, 0.2, 0], [-0.2, 0.2, 0]]
expect:
  accessible: true
  direction: "-x"
  sample_index: 4
  retrievable: {"-x": true}
