format: visaccess/scene-1
# Pins: with the global environment (locality_radius: global) a far obstacle counts. A
# board 22 cm above a block blocks lifting it. locality_local_free.yaml is the same scene
# with a locality radius of 0.15 m, where the answer flips.
#
# Geometry (world, metres). Block |x|, |y| <= 0.03, z in [0, 0.08] on a table; board
# |x|, |y| <= 0.10, z in [0.30, 0.32], inside the workspace.
# - "-z" (the only access): the board covers the block's footprint in front of its bottom
#   face: not retrievable, so nothing is accessible.
name: locality_global_blocked
workspace:
  min: [-0.15, -0.15, -0.02]
  max: [ 0.15,  0.15,  0.40]
analysis:
  resolution: 0.001
  locality_radius: global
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
  accessible: false
  retrievable: {"-z": false}
