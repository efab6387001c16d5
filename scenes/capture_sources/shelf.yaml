format: visaccess/scene-1
# The truth behind captured_shelf: a block on a shelf board inside a bookcase compartment
# (board, back wall, upper board, side walls), as solids. `visaccess capture` of this scene
# from the front (scripts/make-fixture-clouds) gives scenes/clouds/captured_shelf.ply.
name: shelf_truth
workspace:
  min: [-0.25, -0.25, -0.02]
  max: [ 0.25,  0.25,  0.45]
gripper: ../grippers/small_parallel.yaml
target: block
objects:
  - id: block
    model: ../objects/five_way_block.yaml
    pose: {position: [0, 0, 0.06]}
obstacles:
  - id: board           # top face at z = 0
    box: {size: [0.50, 0.30, 0.02]}
    pose: {position: [0, 0, -0.01]}
  - id: back_wall       # front face at y = 0.15
    box: {size: [0.50, 0.02, 0.40]}
    pose: {position: [0, 0.16, 0.20]}
  - id: upper_board     # z in [0.20, 0.22]
    box: {size: [0.50, 0.30, 0.02]}
    pose: {position: [0, 0, 0.21]}
  - id: left_wall       # inner face at x = -0.22
    box: {size: [0.02, 0.30, 0.22]}
    pose: {position: [-0.23, 0, 0.11]}
  - id: right_wall      # inner face at x = 0.22
    box: {size: [0.02, 0.30, 0.22]}
    pose: {position: [0.23, 0, 0.11]}
