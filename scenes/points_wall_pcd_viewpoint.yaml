format: visaccess/scene-1
# Pins: a binary PCD with fields in an odd order (intensity first) and a non-identity
# VIEWPOINT is read as PCL reads it: the VIEWPOINT is metadata and does not move the
# points; the obstacle's `pose:` does. (scenes/clouds/right_wall_sensor.pcd, written by
# scripts/make-fixture-clouds.)
#
# Geometry (world, metres). The paper's cereal box, |x| <= 0.095, |y| <= 0.035,
# z in [0, 0.30], with only its right neighbour, seen as its inner face x = 0.135
# (|y| <= 0.15, z in [0, 0.40], every 4 mm). The file holds the face in a sensor frame S,
# world = T s with T = (0.5, 0, 0.3) and a 90 degree yaw; `pose:` is T, and so is the
# VIEWPOINT. Applying the VIEWPOINT as well would put the face near x = 0.5, y = 0.5.
# - "-x" (priority 2, first in file order): the gripper comes from +x and the box leaves
#   toward +x, into the face's cells: not retrievable.
# - "+x" (priority 2): the box leaves toward -x, where nothing stands: retrievable; the
#   gripper comes from -x and fits at the centre sample (4, z = 0.15): chosen.
# A VIEWPOINT applied twice would leave "-x" free, and "-x" would be chosen.
name: points_wall_pcd_viewpoint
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
  - id: right_neighbour_face
    points: clouds/right_wall_sensor.pcd
    pose: {position: [0.5, 0, 0.3], orientation: {rpy: [0, 0, 1.5707963267948966]}}
octree:
  resolution: 0.004
  levels:
    - {within: 0.20, cell: 0.004}
    - {cell: 0.008}
expect:
  accessible: true
  direction: "+x"
  sample_index: 4
  retrievable: {"-x": false, "+x": true}
