format: visaccess/scene-1
# Pins: a cylinder target (a can), accessible down its axis at a single contact point
# (the paper's footnote: one contact point, samples: 1) and from the side.
#
# Geometry (world, metres). Can r = 0.033, z in [0, 0.12], axis z, alone on a table.
# - "-z" (priority 2): lifted off the table, nothing above: retrievable. One sample, the
#   lid's centre (0, 0, 0.12); jaws along x: fingers at |x| in [0.045, 0.055] (12 mm
#   beyond the can), tips at z = 0.06; palm on the lid: accessible, chosen (index 0).
# - "-x" (priority 1; from +x, pulled toward +x): nothing beside the can; the table is
#   edge-on: retrievable. Centre sample (0.033, 0, 0.06), on the vertex line at angle 0:
#   fingers at |y| in [0.045, 0.055], z in [0.05, 0.07], tips at x = -0.027; the palm's
#   face touches the can's side line: accessible.
name: cylinder_target
workspace:
  min: [-0.15, -0.15, -0.02]
  max: [ 0.15,  0.15,  0.25]
analysis:
  resolution: 0.001
gripper: grippers/small_parallel.yaml
target: can
objects:
  - id: can
    model: objects/soda_can.yaml
    pose: {position: [0, 0, 0.06]}
planes:
  - id: table
    polygon: [[-0.2, -0.2, 0], [0.2, -0.2, 0], [0.2, 0.2, 0], [-0.2, 0.2, 0]]
expect:
  accessible: true
  direction: "-z"
  sample_index: 0
  retrievable: {"-z": true, "-x": true}
  direction_accessible: {"-z": true, "-x": true}
