format: visaccess/scene-1
# Pins: in conservative mode a resting contact along the view stays a contact. A block
# stands on a table and is lifted; the gripper's palm rests on its top face.
#
# Geometry (world, metres). Block |x|, |y| <= 0.03, z in [0, 0.08] on a table (z = 0).
# - "-z" (lifted): the back faces are the block's bottom (z = 0), flat in the grid, so its
#   far bound is its depth exactly; the table under it has that same depth as its near
#   bound: equal depths, inside the 0.5 mm tolerance: retrievable. Around the block the
#   squares on its edge hold only the block's own side faces (edge-on, not back faces) and
#   the table, which lies behind nothing of the block.
# - The gripper comes from above onto (0, 0, 0.08): the palm's underside rests on the top
#   face (the same depth again), fingers at |y| in [0.045, 0.055], 1.5 cm (15 pixels) from
#   the block's sides, ending 2 cm above the table: accessible at sample 0.
name: resting_lift_conservative
workspace:
  min: [-0.15, -0.15, -0.02]
  max: [ 0.15,  0.15,  0.25]
analysis:
  resolution: 0.001
  contact_tolerance: 0.0005
  conservative: true
gripper: grippers/small_parallel.yaml
target: block
objects:
  - id: block
    model: objects/small_block.yaml
    pose: {position: [0, 0, 0.04]}
planes:
  - id: table
    polygon: [[-0.2, -0.2, 0], [0.2, -0.2, 0], [0.2, 0.2, 0], [-0.2, 0.2, 0]]
expect:
  accessible: true
  direction: "-z"
  sample_index: 0
  retrievable: {"-z": true}
