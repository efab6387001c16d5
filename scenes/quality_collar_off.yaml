format: visaccess/scene-1
# Pins: without quality, a gripper that cannot reach the contact point is not accessible:
# quality_collar.yaml's scene, quality off. The fingers' tips (z = 0.06 at the contact
# point) are 2 cm into the collar (top at z = 0.08), so "-z" is blocked; "+x" and "-x" are
# not retrievable (the collar's walls): nothing is accessible. See quality_collar.yaml for
# the geometry.
name: quality_collar_off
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
obstacles:
  - box: {size: [0.16, 0.045, 0.08]}
    pose: {position: [0, 0.0575, 0.04]}
  - box: {size: [0.16, 0.045, 0.08]}
    pose: {position: [0, -0.0575, 0.04]}
  - box: {size: [0.045, 0.07, 0.08]}
    pose: {position: [0.0575, 0, 0.04]}
  - box: {size: [0.045, 0.07, 0.08]}
    pose: {position: [-0.0575, 0, 0.04]}
expect:
  accessible: false
  retrievable: {"+x": false, "-x": false, "-z": true}
  direction_accessible: {"-z": false}
