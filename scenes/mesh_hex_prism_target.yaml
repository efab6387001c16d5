format: visaccess/scene-1
# Pins: a target read from a mesh file (meshes/hex_prism.obj, closed and outward: the loader
# refuses it otherwise), tested by its own shape, not its bounding box.
#
# Geometry (world, metres). Hexagonal prism on a table, axis z, z in [0, 0.10]; its
# outline has vertices at radius 0.04, angles 0, 60, ..., 300 deg: x in [-0.04, 0.04],
# flats at y = +-0.034641. A thin post x in [0.033, 0.039], y in [0.028, 0.034],
# z in [0, 0.15] stands inside the corner of the prism's bounding box (x <= 0.04,
# y <= 0.0346) but outside the hexagon: for its nearest corner (0.033, 0.028),
# cos30 * 0.033 + sin30 * 0.028 = 0.0426 > 0.0346 (the flat at 30 deg), i.e. 7.9 mm out.
# - "-z" retrievable: the post is taller than the prism but not over its footprint (a
#   bounding-box test would call it blocked: the post is over the box's bottom face).
# - The one sample, the lid's centre (0, 0, 0.10): fingers at |y| in [0.045, 0.055]
#   (10.4 mm beyond the flats), |x| <= 0.01; palm |x| <= 0.02, 13 mm from the post:
#   accessible.
name: mesh_hex_prism_target
workspace:
  min: [-0.15, -0.15, -0.02]
  max: [ 0.15,  0.15,  0.25]
analysis:
  resolution: 0.001
gripper: grippers/small_parallel.yaml
target: prism
objects:
  - id: prism
    model: objects/hex_prism.yaml
    pose: {position: [0, 0, 0.05]}
planes:
  - id: table
    polygon: [[-0.2, -0.2, 0], [0.2, -0.2, 0], [0.2, 0.2, 0], [-0.2, 0.2, 0]]
obstacles:
  - id: corner_post
    box: {size: [0.006, 0.006, 0.15]}
    pose: {position: [0.036, 0.031, 0.075]}
expect:
  accessible: true
  direction: "-z"
  sample_index: 0
  retrievable: {"-z": true}
