format: visaccess/scene-1
# Pins: a captured scene among clutter gives the answer of its solids. The cloud is what
# the simulated range sensor sees of capture_sources/clutter.yaml from the front and above:
# eye (0.08, -0.5, 0.35) looking at (0, 0, 0.06), 320 x 240 pixels, 60 degrees, 0.5 mm
# depth noise, seed 1 (scripts/make-fixture-clouds).
#
# Geometry (world, metres). Block |x|, |y| <= 0.03, z in [0, 0.12] on a table z = 0.
# Box x in [0.06, 0.10] and box x in [-0.10, -0.06] (both y in [-0.02, 0.04]) beside it,
# a tall box y in [0.06, 0.10] behind it, a board z in [0.20, 0.22] hanging above it.
# - RANSAC keeps one plane, the table: no other surface has 8000 points within 4 mm (the
#   boxes' front faces, near y = -0.02, have about 2400, and with min_points 2000 they would
#   become a wall across the block's way out: a real pipeline's hazard).
# - "-z": the hanging board's cells block lifting. "-x", "+x": the box on that side;
#   "-y": the tall box. Each not retrievable.
# - "+y" (the gripper from the front, the block leaves toward the sensor): free, and the
#   gripper's palm (|x| <= 0.065, y <= -0.03) passes in front of the side boxes (y >= -0.02):
#   accessible, as in the solid scene.
#
# side_tolerance 1 mm: the fitted floor (RANSAC on noisy points, 4 mm inliers) tilts by a
# fraction of a milliradian and rises up to about 0.5 mm into the block's sideways retreat
# along it. With side_tolerance 0 the oracles, seeing the plane edge-on, still call that
# retreat free, and compare --exact (which does not) calls it a collision with the plane:
# the block eroded by 1 mm across each view is what both decide alike (issue 22).
name: captured_clutter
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
  cloud: clouds/captured_clutter.ply
  pose: {position: [0.08, -0.5, 0.35], orientation: {xyzw: [0.862432617, 0.0685586071, -0.0397416839, -0.499930292]}}
  planes: {max: 2, distance: 0.004, min_points: 8000}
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
