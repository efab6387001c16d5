format: visaccess/scene-1
# Pins: min_clearance rejects every sample. clearance_decides.yaml's scene with
# min_clearance 20 mm: the samples have 5.47 mm (sample 2, beside the post) and 14.84 mm
# (the others, limited by the block between the jaws: (0.09 - 0.06) / 2 = 15 mm, less the
# pixel-centre and bisection steps) of sideways room, all below it: "-z" is retrievable,
# every sample is free as it is, and nothing is accessible. See clearance_decides.yaml for
# the geometry.
name: clearance_rejects_all
workspace:
  min: [-0.20, -0.20, -0.02]
  max: [ 0.20,  0.20,  0.30]
analysis:
  resolution: 0.001
  clearance: true
  min_clearance: 0.02
gripper: grippers/small_parallel.yaml
target: block
objects:
  - id: block
    model: objects/slim_block.yaml
    pose: {position: [0, 0, 0.06]}
planes:
  - id: table
    polygon: [[-0.25, -0.25, 0], [0.25, -0.25, 0], [0.25, 0.25, 0], [-0.25, 0.25, 0]]
obstacles:
  - id: post
    box: {size: [0.03, 0.02, 0.10]}
    pose: {position: [0, 0.07, 0.05]}
expect:
  accessible: false
  retrievable: {"-z": true}
  direction_accessible: {"-z": false}
