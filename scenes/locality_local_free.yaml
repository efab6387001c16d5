format: visaccess/scene-1
# Pins: a locality radius (paper VII-B) drops geometry outside the sphere around the
# target's centre. locality_global_blocked.yaml with locality_radius 0.15 m: the board
# that blocked lifting the block now lies outside the sphere, and the block is accessible.
#
# Geometry (world, metres). Block |x|, |y| <= 0.03, z in [0, 0.08]: centre (0, 0, 0.04).
# Board z in [0.30, 0.32]: its nearest point is 0.26 m from the centre, 11 cm outside the
# sphere. The radius is above the paper's minimum (the gripper's length, finger 0.06 +
# palm 0.03, plus half the block's 6 cm width: 0.12): the gripper (up to z = 0.11) and the
# table under the block are inside it.
# - "-z": nothing within the sphere is above the block: retrievable; the one sample
#   (top centre) has fingers at |y| in [0.045, 0.055] ending 2 cm above the table:
#   accessible.
name: locality_local_free
workspace:
  min: [-0.15, -0.15, -0.02]
  max: [ 0.15,  0.15,  0.40]
analysis:
  resolution: 0.001
  locality_radius: 0.15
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
