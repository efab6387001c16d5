format: visaccess/scene-1
# Pins: geometry outside the workspace takes no part. The board that blocks lifting the
# block in locality_global_blocked.yaml (z in [0.30, 0.32]) lies here above the
# workspace's top (z = 0.25, 5 cm below it), so the block is accessible from the top.
#
# Geometry (world, metres). Block |x|, |y| <= 0.03, z in [0, 0.08] on a table; board
# |x|, |y| <= 0.10, z in [0.30, 0.32].
# - "-z": nothing in the workspace above the block: retrievable; the one sample (top
#   centre) has its gripper inside the workspace (up to z = 0.11): accessible.
name: workspace_excludes_obstacle
workspace:
  min: [-0.15, -0.15, -0.02]
  max: [ 0.15,  0.15,  0.25]
analysis:
  resolution: 0.001
gripper: grippers/small_parallel.yaml
target: block
objects:
  - id: block
    model: objects/small_block.yaml
    pose: {position: [0, 0, 0.04]}
planes:
  - id: table
    polygon: [[-0.2, -0.2, 0], [0.2, -0.2, 0], [0.2, 0.2, 0], [-0.2, 0.2, 0]]
obstacles:
  - id: board
    box: {size: [0.20, 0.20, 0.02]}
    pose: {position: [0, 0, 0.31]}
expect:
  accessible: true
  direction: "-z"
  sample_index: 0
  retrievable: {"-z": true}
