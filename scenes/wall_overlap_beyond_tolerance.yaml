format: visaccess/scene-1
# Pins: the contact tolerance forgives contact, not overlap. touching_wall with the wall
# moved 2 mm into the block (4 times the 0.5 mm tolerance): nothing is retrievable.
#
# Geometry (world, metres). Block x in [-0.05, 0.03], |y| <= 0.03, z in [0, 0.12]; wall
# x in [0.028, 0.048], |y| <= 0.10, z in [0, 0.20].
# - "-x": the wall is in front of the block's back face (x = -0.05): not retrievable.
# - "+x": the wall's face x = 0.028 lies 2 mm in front of the back face x = 0.03, over
#   the whole face: not retrievable.
# - "-z": the wall covers the strip x in [0.028, 0.03] of the block's footprint (2 pixels
#   of 1 mm) above its bottom face: not retrievable.
name: wall_overlap_beyond_tolerance
workspace:
  min: [-0.15, -0.15, -0.02]
  max: [ 0.15,  0.15,  0.25]
analysis:
  resolution: 0.001
  contact_tolerance: 0.0005
gripper: grippers/small_parallel.yaml
target: block
objects:
  - id: block
    model: objects/wall_block.yaml
    pose: {position: [-0.01, 0, 0.06]}
planes:
  - id: table
    polygon: [[-0.2, -0.2, 0], [0.2, -0.2, 0], [0.2, 0.2, 0], [-0.2, 0.2, 0]]
obstacles:
  - id: wall
    box: {size: [0.02, 0.20, 0.20]}
    pose: {position: [0.038, 0, 0.10]}
expect:
  accessible: false
  retrievable: {"-x": false, "+x": false, "-z": false}
