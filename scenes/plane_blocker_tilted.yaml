format: visaccess/scene-1
# Pins: a plane feature that is not axis-aligned (a polygon tilted about both x and y)
# blocks like any surface: it is two-sided and zero-thick, and seen obliquely.
#
# Geometry (world, metres). Block |x|, |y| <= 0.03, z in [0, 0.12] on a table. Tilted
# plane z = 0.20 + 0.5 x + 0.25 y over |x|, |y| <= 0.10 (corners at z 0.125 .. 0.275).
# - "-z" (priority 2; lifted): over the block's footprint the plane is at
#   z >= 0.20 - 0.015 - 0.0075 = 0.1775, in front of the bottom face: not retrievable.
# - "-x" (priority 1; from +x, pulled toward +x): in the column |y| <= 0.03, z <= 0.12,
#   x >= -0.03 the plane would need x <= -0.16 - 0.5 y < -0.1: it is not there:
#   retrievable. The gripper (palm x in [0.03, 0.06], |y| <= 0.065, z in [0.04, 0.08]) is
#   12 cm below the plane: accessible, chosen.
name: plane_blocker_tilted
workspace:
  min: [-0.15, -0.15, -0.02]
  max: [ 0.15,  0.15,  0.30]
analysis:
  resolution: 0.001
gripper: grippers/small_parallel.yaml
target: block
objects:
  - id: block
    model: objects/top_or_side_block.yaml
    pose: {position: [0, 0, 0.06]}
planes:
  - id: table
    polygon: [[-0.2, -0.2, 0], [0.2, -0.2, 0], [0.2, 0.2, 0], [-0.2, 0.2, 0]]
  - id: slanted_board
    polygon: [[-0.1, -0.1, 0.125], [0.1, -0.1, 0.225], [0.1, 0.1, 0.275], [-0.1, 0.1, 0.175]]
expect:
  accessible: true
  direction: "-x"
  sample_index: 0
  retrievable: {"-z": false, "-x": true}
