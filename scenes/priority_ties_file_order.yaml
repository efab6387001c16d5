format: visaccess/scene-1
# Pins: accesses are tried by priority, highest first, and ties keep file order. The
# object lists "-z" (priority 0), then "+x" and "-x" (both priority 1); all three are
# accessible, so the chosen one is "+x": of higher priority than "-z" although listed
# after it, and ahead of "-x" (same priority) because it is listed first.
#
# Geometry (world, metres). Block |x|, |y| <= 0.03, z in [0, 0.12] alone on a table.
# - "+x" / "-x": side grasps at (-+0.03, 0, 0.06), jaws along y: fingers at
#   |y| in [0.045, 0.055], z in [0.05, 0.07], nothing around: both accessible.
# - "-z": top grasp, nothing above: accessible.
name: priority_ties_file_order
workspace:
  min: [-0.15, -0.15, -0.02]
  max: [ 0.15,  0.15,  0.25]
analysis:
  resolution: 0.001
gripper: grippers/small_parallel.yaml
target: block
objects:
  - id: block
    model: objects/tie_block.yaml
    pose: {position: [0, 0, 0.06]}
planes:
  - id: table
    polygon: [[-0.2, -0.2, 0], [0.2, -0.2, 0], [0.2, 0.2, 0], [-0.2, 0.2, 0]]
expect:
  accessible: true
  direction: "+x"
  sample_index: 0
  direction_accessible: {"-z": true, "+x": true, "-x": true}
