format: visaccess/scene-1
# Pins: far mode (paper VII-C) stops at the first accessible direction; the directions
# after it are not evaluated. Same geometry as near_mode.yaml.
#
# Geometry (world, metres). Block x, y in [-0.03, 0.03], z in [0, 0.12] on a table; a
# wall x in [0.08, 0.10], |y| <= 0.10, z in [0, 0.20], 5 cm off the block's +x face.
# Directions by priority: "-x" (3), "-z" (2), "-y" (1).
# - "-x": pulled out toward +x, into the wall, which covers the block's whole footprint in
#   front of its back (-x) face: not retrievable, evaluated.
# - "-z": pulled up, nothing above; the centre sample (index 1 of 3) is free (palm
#   |x| <= 0.02, fingers at |y| in [0.045, 0.055], far from the wall): accessible, and the
#   analysis stops here.
# - "-y": would be accessible (see near_mode), but is not evaluated.
name: far_mode
workspace:
  min: [-0.15, -0.15, -0.02]
  max: [ 0.15,  0.15,  0.25]
analysis:
  resolution: 0.001
  mode: far
gripper: grippers/small_parallel.yaml
target: block
objects:
  - id: block
    model: objects/block_three_ways.yaml
    pose: {position: [0, 0, 0.06]}
planes:
  - id: table
    polygon: [[-0.2, -0.2, 0], [0.2, -0.2, 0], [0.2, 0.2, 0], [-0.2, 0.2, 0]]
obstacles:
  - id: wall
    box: {size: [0.02, 0.20, 0.20]}
    pose: {position: [0.09, 0, 0.10]}
expect:
  accessible: true
  direction: "-z"
  sample_index: 1
  retrievable: {"-x": false, "-z": true}
  evaluated: {"-x": true, "-z": true, "-y": false}
