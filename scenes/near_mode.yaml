format: visaccess/scene-1
# Pins: near mode (paper VII-C) evaluates every direction, also those after the chosen
# one. Same geometry as far_mode.yaml; the answer is the same, but "-y" is evaluated too.
#
# Geometry (world, metres). Block x, y in [-0.03, 0.03], z in [0, 0.12] on a table; a
# wall x in [0.08, 0.10], |y| <= 0.10, z in [0, 0.20].
# - "-x" (priority 3): pulled out into the wall: not retrievable.
# - "-z" (priority 2): free from the top; centre sample 1 of 3 accessible: chosen.
# - "-y" (priority 1): pulled out toward +y, nothing there: retrievable. The gripper comes
#   from +y with its x along world x: fingers at |x| in [0.045, 0.055], z in [0.05, 0.07],
#   from y = 0.03 to -0.03; palm |x| <= 0.065, z in [0.04, 0.08], y in [0.03, 0.06]. The
#   wall starts at x = 0.08, 15 mm beyond the palm; the table is edge-on: accessible.
name: near_mode
workspace:
  min: [-0.15, -0.15, -0.02]
  max: [ 0.15,  0.15,  0.25]
analysis:
  resolution: 0.001
  mode: near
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
  retrievable: {"-x": false, "-z": true, "-y": true}
  direction_accessible: {"-x": false, "-z": true, "-y": true}
  evaluated: {"-x": true, "-z": true, "-y": true}
