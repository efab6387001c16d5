format: visaccess/scene-1
# The truth behind captured_open_box (the paper's Fig. 12, a refrigerator): a block inside
# a box open toward +x (floor, ceiling, back wall, two side walls), as solids.
# `visaccess capture` of this scene through the opening (scripts/make-fixture-clouds)
# gives scenes/clouds/captured_open_box.ply.
name: open_box_truth
workspace:
  min: [-0.25, -0.25, -0.04]
  max: [ 0.30,  0.25,  0.30]
gripper: ../grippers/small_parallel.yaml
target: block
objects:
  - id: block
    model: ../objects/five_way_block.yaml
    pose: {position: [0, 0, 0.06]}
obstacles:
  # The walls end at different depths toward the opening, as a refrigerator's do: their
  # front edges are not one plane (which RANSAC would take for a wall across the opening).
  - id: floor           # top face at z = 0, x in [-0.16, 0.20]
    box: {size: [0.36, 0.32, 0.02]}
    pose: {position: [0.02, 0, -0.01]}
  - id: ceiling         # z in [0.20, 0.22], x in [-0.16, 0.14]
    box: {size: [0.30, 0.32, 0.02]}
    pose: {position: [-0.01, 0, 0.21]}
  - id: back_wall       # inner face at x = -0.14
    box: {size: [0.02, 0.32, 0.24]}
    pose: {position: [-0.15, 0, 0.10]}
  - id: left_wall       # inner face at y = 0.14, x in [-0.16, 0.17]
    box: {size: [0.33, 0.02, 0.24]}
    pose: {position: [0.005, 0.15, 0.10]}
  - id: right_wall      # inner face at y = -0.14, x in [-0.16, 0.17]
    box: {size: [0.33, 0.02, 0.24]}
    pose: {position: [0.005, -0.15, 0.10]}
