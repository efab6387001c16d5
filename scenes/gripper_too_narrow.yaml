format: visaccess/scene-1
# Pins: an object wider than the gripper's opening is retrievable but not accessible:
# the fingers land on it.
#
# Geometry (world, metres). Block x, y in [-0.06, 0.06], z in [0, 0.10] alone on a table.
# - "-z" retrievable: nothing above it; its bottom face rests on the table (contact).
# - Every sample (x = -0.03, 0, 0.03 on the top face) puts the fingers at |y| in
#   [0.045, 0.055], inside the block's 12 cm width along the closing axis (the opening is
#   9 cm): the finger tips (z = 0.04) lie 6 cm behind the block's top face (z = 0.10),
#   far beyond the 0.5 mm contact tolerance. No sample is accessible.
name: gripper_too_narrow
workspace:
  min: [-0.15, -0.15, -0.02]
  max: [ 0.15,  0.15,  0.25]
analysis:
  resolution: 0.001
gripper: grippers/small_parallel.yaml
target: block
objects:
  - id: block
    model: objects/wide_block.yaml
    pose: {position: [0, 0, 0.05]}
planes:
  - id: table
    polygon: [[-0.2, -0.2, 0], [0.2, -0.2, 0], [0.2, 0.2, 0], [-0.2, 0.2, 0]]
expect:
  accessible: false
  retrievable: {"-z": true}
  direction_accessible: {"-z": false}
