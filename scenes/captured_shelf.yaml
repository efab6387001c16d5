format: visaccess/scene-1
# Pins: a captured scene (paper III) gives the answer of the solids it was captured from.
# The cloud is what the simulated range sensor sees of capture_sources/shelf.yaml (a block
# on a shelf board in a bookcase compartment) from the front and above: eye
# (0.02, -0.6, 0.3) looking at (0, 0, 0.08), 320 x 240 pixels, 60 degrees, 0.5 mm depth
# noise, seed 1 (scripts/make-fixture-clouds). Surfaces the sensor cannot see (behind the
# block, under the upper board) have no points.
#
# Geometry (world, metres). Block |x|, |y| <= 0.03, z in [0, 0.12]. Board top z = 0, back
# wall y >= 0.15, upper board z in [0.20, 0.22], side walls |x| >= 0.22.
# - RANSAC finds two planes: the back wall (y = 0.15, the most points) and the board
#   (z = 0). The block's points (within 6 mm of it) are removed; the rest (the upper board's
#   top and front, the side walls, the edges the planes did not take) go into the octree.
# - "-z" (priority 3): the block leaves upward into the upper board's cells: not retrievable.
# - "-x", "+x": sliding sideways meets the side walls' cells; "-y": the block leaves
#   toward +y into the back wall (a plane: its hull covers the block's shadow on the wall).
# - "+y" (the gripper comes from the front, the block leaves toward the sensor): free,
#   and the gripper fits: accessible, as in the solid scene.
#
# side_tolerance 1 mm: the fitted floor (RANSAC on noisy points, 4 mm inliers) tilts by a
# fraction of a milliradian and rises up to about 0.5 mm into the block's sideways retreat
# along it. With side_tolerance 0 the oracles, seeing the plane edge-on, still call that
# retreat free, and compare --exact (which does not) calls it a collision with the plane:
# the block eroded by 1 mm across each view is what both decide alike (issue 22).
name: captured_shelf
workspace:
  min: [-0.25, -0.25, -0.02]
  max: [ 0.25,  0.25,  0.45]
analysis:
  side_tolerance: 0.001
gripper: grippers/small_parallel.yaml
target: block
objects:
  - id: block
    model: objects/five_way_block.yaml
    pose: {position: [0, 0, 0.06]}
capture:
  cloud: clouds/captured_shelf.ply
  pose: {position: [0.02, -0.6, 0.3], orientation: {xyzw: [-0.819668573, -0.0136573502, 0.00954061293, 0.572595742]}}
  planes: {max: 2, distance: 0.004, min_points: 2000}
  object_margin: 0.006
octree:
  resolution: 0.004
  levels:
    - {within: 0.15, cell: 0.004}
    - {within: 0.30, cell: 0.008}
    - {cell: 0.016}
expect:
  accessible: true
  direction: "+y"
  sample_index: 0
  retrievable: {"-z": false, "-x": false, "+x": false, "-y": false, "+y": true}
