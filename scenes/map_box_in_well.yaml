format: visaccess/scene-1
# Pins: an accessibility map whose free set is known in closed form (issue 25): a block at
# the bottom of a square well. engine/tests/test_access_map.cpp maps it over the sphere and
# checks every direction more than 0.5 deg from the boundary against the formula below.
#
# Geometry (world, metres). Block |x|, |y| <= 0.03, z in [0, 0.08] on the floor z = 0;
# four walls, inner faces at |x| = 0.07 and |y| = 0.07 (clearance g = 4 cm on every side),
# 2 cm thick, z in [0, H], H = 0.2. Plain counting, no side tolerance, 0.5 mm grid.
#
# The closed form. Let w = -d be the way out, unit. Pulled along w the block must climb H
# (its bottom, z = 0, to the walls' top) while its sides travel sideways by H |w_x| / w_z
# and H |w_y| / w_z: FREE exactly when w_z > 0, |w_x| / w_z < g / H and |w_y| / w_z < g / H
# (a square cone around +z, half-angle atan(0.2) = 11.3 deg along the axes, 15.8 deg toward
# the corners); BLOCKED otherwise: a bottom edge meets a wall below its top, or (w_z <= 0)
# the floor or a wall lies in front of the back faces. The floor under the block is a
# resting contact (equal depths, inside the tolerance). On the grid the bottom edge is
# sampled within a pixel (0.5 mm) of the corner: the boundary moves by under 0.3 deg.
# The stored access "-z" (w = +z): free; the gripper from above (palm 13 x 4 cm, fingers at
# |y| in [0.045, 0.055], inside the 7 cm walls): accessible at sample 0.
name: map_box_in_well
workspace:
  min: [-0.12, -0.12, -0.02]
  max: [ 0.12,  0.12,  0.30]
analysis:
  resolution: 0.0005
  contact_tolerance: 0.0005
gripper: grippers/small_parallel.yaml
target: block
objects:
  - id: block
    model: objects/small_block.yaml
    pose: {position: [0, 0, 0.04]}
planes:
  - id: floor
    polygon: [[-0.3, -0.3, 0], [0.3, -0.3, 0], [0.3, 0.3, 0], [-0.3, 0.3, 0]]
obstacles:
  - id: wall_px
    box: {size: [0.02, 0.18, 0.2]}
    pose: {position: [0.08, 0, 0.1]}
  - id: wall_nx
    box: {size: [0.02, 0.18, 0.2]}
    pose: {position: [-0.08, 0, 0.1]}
  - id: wall_py
    box: {size: [0.14, 0.02, 0.2]}
    pose: {position: [0, 0.08, 0.1]}
  - id: wall_ny
    box: {size: [0.14, 0.02, 0.2]}
    pose: {position: [0, -0.08, 0.1]}
expect:
  accessible: true
  direction: "-z"
  sample_index: 0
  retrievable: {"-z": true}
  occluded_samples: {"-z": 0}
  gripper_occluded_samples: {"-z": {0: 0}}
