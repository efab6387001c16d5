format: visaccess/scene-1
# Pins: contact_order: listed tries the samples in curve order, index 0 first. Same scene
# as contact_order_top.yaml: every sample is free, so index 0 (the lowest) is chosen,
# where `top` chooses 4 and `center` 2.
#
# Geometry (world, metres). Tall block |x|, |y| <= 0.03, z in [0, 0.20] alone on a table,
# gripped from +x at (0.03, 0, z_k), z_k = 0.03 + 0.035 k for k = 0..4. Sample 0 at
# z = 0.03: fingers z in [0.02, 0.04] beside the block, palm z in [0.01, 0.05], clear of
# the table (edge-on along this view anyway): accessible.
name: contact_order_listed
workspace:
  min: [-0.15, -0.15, -0.02]
  max: [ 0.15,  0.15,  0.25]
analysis:
  resolution: 0.001
  contact_order: listed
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
  sample_index: 0
  retrievable: {"-x": true}
