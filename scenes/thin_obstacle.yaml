format: visaccess/scene-1
# Pins: an obstacle just wider than a pixel is seen. A rod 1.5 mm thick (1.5 pixels at
# 1 mm) crosses 7 cm above a block and blocks lifting it.
#
# Geometry (world, metres). Block |x|, |y| <= 0.03, z in [0, 0.08] on a table. Rod
# x in [-0.00075, 0.00075], |y| <= 0.10, z in [0.14925, 0.15075]. Looking down, the grid's
# columns have centres at x = -0.15 + (i + 0.5) 0.001: the rod covers the two at
# x = -0.0005 and 0.0005 (a quarter pixel inside each of its edges), along the block's
# whole 6 cm: 2 columns x 60 rows = 120 occluded samples of the bottom face (expect pins it).
# - "-z" (the only access): not retrievable, so nothing is accessible.
name: thin_obstacle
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
  - id: rod
    box: {size: [0.0015, 0.20, 0.0015]}
    pose: {position: [0, 0, 0.15]}
expect:
  accessible: false
  retrievable: {"-z": false}
  occluded_samples: {"-z": 120}  # the rod's two pixel columns (above) along the block's 6 cm
