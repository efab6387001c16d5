format: visaccess/scene-1
# Pins: the paper's Figs. 4 and 5 with the real object: the YCB cracker box's scanned mesh
# (objects/ycb_cracker_box.yaml; a mesh in the dataset's frame, not centred on its origin)
# standing on a table between two neighbours, as paper_cereal_box's cereal box does. It must
# load and be placed where its pose says, and the verdicts are the paper's.
#
# Placement. Yaw -90 deg maps the mesh's (x, y, z) to world (y, -x, z): its 16 cm width runs
# along world x, its thin side along y. The translation (0.0141, -0.0129, 0.0032) puts the
# mesh's bounding box centre over the origin and its lowest point (z = -0.0032 in the mesh) on
# the table: world x -0.0821..0.0820, |y| <= 0.0359, z 0..0.2134.
# Neighbours 4 cm from its faces along x: inner faces at x = -+0.122.
# - "-y", "+y" (priority 2: from the narrow faces; in the world from +x and from -x): the box
#   leaves sideways into a neighbour: not retrievable.
# - "-z" (from the top): free, and the jaws (closing along world y, 9 mm clear of the thin
#   side each way) meet nothing: accessible at every sample, the centre one (4 of 9) chosen.
# - "+z" (from below): the box would leave through the table: not retrievable.
name: real_cracker_box
workspace:
  min: [-0.30, -0.30, -0.02]
  max: [ 0.30,  0.30, 0.50]
analysis:
  resolution: 0.0005
  contact_tolerance: 0.0005
gripper: grippers/small_parallel.yaml
target: cracker_box
objects:
  - id: cracker_box
    model: objects/ycb_cracker_box.yaml
    pose: {position: [0.0141, -0.0129, 0.0032], orientation: {rpy: [0, 0, -1.5707963267948966]}}
planes:
  - id: table
    polygon: [[-0.3, -0.3, 0], [0.3, -0.3, 0], [0.3, 0.3, 0], [-0.3, 0.3, 0]]
obstacles:
  - id: left_neighbour
    box: {size: [0.05, 0.30, 0.40]}
    pose: {position: [-0.147, 0, 0.20]}
  - id: right_neighbour
    box: {size: [0.05, 0.30, 0.40]}
    pose: {position: [0.147, 0, 0.20]}
expect:
  accessible: true
  direction: "-z"
  sample_index: 4
  retrievable: {"-y": false, "+y": false, "-z": true, "+z": false}
