format: visaccess/scene-1
# Pins: analysis.priorities replaces the stored priorities on the fly (paper IV), and with
# them the order tried and the chosen access. priority_ties_file_order's scene (three free
# accesses, stored priorities "-z" 0, "+x" 1, "-x" 1, so "+x" is chosen there); here
# "-z" becomes 3 and "-x" 2, so the order is "-z", "-x", "+x" and "-z" is chosen.
#
# Geometry (world, metres). Block |x|, |y| <= 0.03, z in [0, 0.12] alone on a table; side
# grasps at (-+0.03, 0, 0.06) and a top grasp at (0, 0, 0.12), jaws along y, nothing
# around: all three accessible.
name: priorities_reorder
workspace:
  min: [-0.15, -0.15, -0.02]
  max: [ 0.15,  0.15,  0.25]
analysis:
  resolution: 0.001
  priorities: {"-x": 2, "-z": 3}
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
  direction: "-z"
  sample_index: 0
  direction_accessible: {"-z": true, "+x": true, "-x": true}
