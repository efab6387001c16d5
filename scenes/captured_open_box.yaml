format: visaccess/scene-1
# Pins: a captured cavity (the paper's Fig. 12, a block in a refrigerator) gives the answer
# of its solids. The cloud is what the simulated range sensor sees of
# capture_sources/open_box.yaml through its opening: eye (0.55, 0.04, 0.25) looking at
# (0, 0, 0.05), 320 x 240 pixels, 60 degrees, 0.5 mm depth noise, seed 1
# (scripts/make-fixture-clouds).
#
# Geometry (world, metres). Block |x|, |y| <= 0.03, z in [0, 0.12] on the floor z = 0;
# ceiling z in [0.20, 0.22]; back wall x <= -0.14; side walls |y| >= 0.14; open toward +x.
# - RANSAC finds the floor (z = 0) and the back wall (x = -0.14). Its inlier distance is
#   2 mm (4 sigma of the noise): at 4 mm the floor took in the bottom strips of the walls
#   and of the block, tilted by 3.7 mrad, and rose 0.4 mm into the block's way out.
# - "-z": the ceiling's cells block lifting. "+x": the back wall; "-y", "+y": the side walls.
# - "-x" (the gripper comes through the opening, the block leaves through it): free, and
#   the gripper (|y| <= 0.065) clears the side walls: accessible, as in the solid scene.
#
# side_tolerance 1 mm: the fitted floor (RANSAC on noisy points, 4 mm inliers) tilts by a
# fraction of a milliradian and rises up to about 0.5 mm into the block's sideways retreat
# along it. With side_tolerance 0 the oracles, seeing the plane edge-on, still call that
# retreat free, and compare --exact (which does not) calls it a collision with the plane:
# the block eroded by 1 mm across each view is what both decide alike (issue 22).
name: captured_open_box
workspace:
  min: [-0.25, -0.25, -0.04]
  max: [ 0.30,  0.25,  0.30]
analysis:
  side_tolerance: 0.001
gripper: grippers/small_parallel.yaml
target: block
objects:
  - id: block
    model: objects/five_way_block.yaml
    pose: {position: [0, 0, 0.06]}
capture:
  cloud: clouds/captured_open_box.ply
  pose: {position: [0.55, 0.04, 0.25], orientation: {xyzw: [0.557602244, 0.59962784, -0.420374002, -0.390911614]}}
  planes: {max: 2, distance: 0.002, min_points: 2000}
  object_margin: 0.006
octree:
  resolution: 0.004
  levels:
    - {within: 0.15, cell: 0.004}
    - {within: 0.30, cell: 0.008}
    - {cell: 0.016}
expect:
  accessible: true
  direction: "-x"
  sample_index: 0
  retrievable: {"-z": false, "-x": true, "+x": false, "-y": false, "+y": false}
