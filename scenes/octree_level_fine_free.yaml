format: visaccess/scene-1
# Pins: the octree's level rule decides an answer. The same few points (XYZ text,
# scenes/clouds/corner_post.xyz: x = 0.093, y = 0.038, z = 0.4465 to 0.4525) stand 3 mm
# beyond the cereal box's +y face, 15 cm above it. octree_level_fine_free and
# octree_level_coarse_blocked differ only in the first level's `within`.
#
# Geometry (world, metres). Box |x| <= 0.095, |y| <= 0.035, z in [0, 0.30]; the paper's
# neighbours block -x and +x and the table blocks +y, so only -y (from the top: the box
# leaves upward) can be accessible. The points are 0.316 m from the box's centre
# (0, 0, 0.15).
# - Within 0.40 m the cell is 4 mm: the points' cell is x in [0.092, 0.096],
#   y in [0.036, 0.040], z in [0.444, 0.456] (three cells), 1 mm clear of the box's upward
#   sweep (y <= 0.035) and of the gripper's (|x| <= 0.09 at the outer samples):
#   -y is retrievable and accessible at the centre sample (4).
# - Within 0.25 m (so the points are beyond it) the cell is 16 mm: the node
#   x in [0.080, 0.096], y in [0.032, 0.048], z in [0.432, 0.464] (two nodes, their centres
#   0.306 and 0.321 m away) is emitted whole, and it reaches 3 mm into the upward sweep over
#   x in [0.080, 0.095]: -y is not retrievable, nothing is accessible.
name: octree_level_fine_free
workspace:
  min: [-0.30, -0.30, -0.02]
  max: [ 0.30,  0.30,  0.58]
analysis:
  resolution: 0.0005
  contact_tolerance: 0.0005
gripper: grippers/small_parallel.yaml
target: cereal_box
objects:
  - id: cereal_box
    model: objects/cereal_box.yaml
    pose: {position: [0, 0, 0.15], orientation: {rpy: [1.5707963267948966, 0, 0]}}
planes:
  - id: table
    polygon: [[-0.3, -0.3, 0], [0.3, -0.3, 0], [0.3, 0.3, 0], [-0.3, 0.3, 0]]
obstacles:
  - id: left_neighbour
    box: {size: [0.05, 0.30, 0.40]}
    pose: {position: [-0.16, 0, 0.20]}
  - id: right_neighbour
    box: {size: [0.05, 0.30, 0.40]}
    pose: {position: [0.16, 0, 0.20]}
  - id: corner_post
    points: clouds/corner_post.xyz
octree:
  resolution: 0.004
  levels:
    - {within: 0.40, cell: 0.004}
    - {cell: 0.016}
expect:
  accessible: true
  direction: "-y"
  sample_index: 4
  retrievable: {"-x": false, "+x": false, "+y": false, "-y": true}
