format: visaccess/scene-1
# Pins: min_overlap rejects the sample that would be chosen. quality_fig9's geometry, but
# the scene's priorities put "-z" above the rest (2 against 1), so without min_overlap
# "-z" (overlap 15.6 %, the only sample of the highest-priority accessible direction)
# would be chosen. With min_overlap 0.3 it is rejected ("-z" not accessible), and "+x"
# (50 %, priority 1) is chosen. Order tried: "-z", "+x", "-x".
#
# Geometry and overlaps: see quality_fig9.yaml (the same obstacles, the same numbers).
name: quality_min_overlap
workspace:
  min: [-0.15, -0.15, -0.02]
  max: [ 0.15,  0.15,  0.25]
analysis:
  resolution: 0.001
  quality: true
  priorities: {"-z": 2}
  min_overlap: 0.3
gripper: grippers/small_parallel.yaml
target: block
objects:
  - id: block
    model: objects/tie_block.yaml
    pose: {position: [0, 0, 0.06]}
planes:
  - id: table
    polygon: [[-0.2, -0.2, 0], [0.2, -0.2, 0], [0.2, 0.2, 0], [-0.2, 0.2, 0]]
obstacles:
  - id: ledge               # over the top grasp's +y finger
    box: {size: [0.03, 0.02, 0.0357]}
    pose: {position: [0, 0.05, 0.09285]}
  - id: post                # beside the side grasp's -y finger
    box: {size: [0.025, 0.02, 0.08]}
    pose: {position: [0.0125, -0.05, 0.04]}
  - id: wall                # behind the block on +x
    box: {size: [0.02, 0.16, 0.15]}
    pose: {position: [0.07, 0, 0.075]}
expect:
  accessible: true
  direction: "+x"
  sample_index: 0
  overlap: [0.49, 0.51]
  direction_overlap: {"-z": [0.14, 0.17], "+x": [0.49, 0.51]}
  direction_accessible: {"-z": false, "+x": true, "-x": false}
  retrievable: {"-x": false}
