format: visaccess/scene-1
# The truth behind captured_clutter: a block on a table among four other things (two low
# boxes beside it, a tall one behind it, a board hanging above it), as solids.
# `visaccess capture` of this scene (scripts/make-fixture-clouds) gives
# scenes/clouds/captured_clutter.ply.
name: clutter_truth
workspace:
  min: [-0.25, -0.25, -0.02]
  max: [ 0.25,  0.25,  0.45]
gripper: ../grippers/small_parallel.yaml
target: block
objects:
  - id: block
    model: ../objects/five_way_block.yaml
    pose: {position: [0, 0, 0.06]}
planes:
  - id: table
    polygon: [[-0.25, -0.25, 0], [0.25, -0.25, 0], [0.25, 0.25, 0], [-0.25, 0.25, 0]]
obstacles:
  - id: box_right       # x in [0.06, 0.10], y in [-0.02, 0.04], z in [0, 0.10]
    box: {size: [0.04, 0.06, 0.10]}
    pose: {position: [0.08, 0.01, 0.05]}
  - id: box_left        # x in [-0.10, -0.06], y in [-0.02, 0.04], z in [0, 0.08]
    box: {size: [0.04, 0.06, 0.08]}
    pose: {position: [-0.08, 0.01, 0.04]}
  - id: tall_box        # x in [-0.04, 0.04], y in [0.06, 0.10], z in [0, 0.20]
    box: {size: [0.08, 0.04, 0.20]}
    pose: {position: [0, 0.08, 0.10]}
  - id: hanging_board   # |x|, |y| <= 0.06, z in [0.20, 0.22]
    box: {size: [0.12, 0.12, 0.02]}
    pose: {position: [0, 0, 0.21]}
