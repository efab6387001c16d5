format: visaccess/scene-1
# paper_cereal_box (the paper's Figs. 4 and 5) with the Franka Emika Panda hand read from its
# URDF (grippers/panda_hand.yaml) instead of the paper's small parallel-jaw gripper: the same
# verdicts, as the hand's box model of the same opening gives them (unit.test_urdf_gripper).
# Pins: -x and +x are blocked by the neighbours, +y by the table; -y (from the top) is free,
# the hand (20.8 cm along the closing axis, the box's 7 cm thickness, fingers 8 cm apart)
# fits at every sample, and the centre sample (index 4 of 9) is chosen. The object counts are
# the paper's (the gripper plays no part in them).
name: panda_paper_cereal_box
workspace:
  min: [-0.30, -0.30, -0.02]
  max: [ 0.30,  0.30,  0.58]
analysis:
  resolution: 0.0005
  contact_tolerance: 0.0005
gripper: grippers/panda_hand.yaml
target: cereal_box
objects:
  - id: cereal_box          # 19 x 7 x 30 cm once stood up: local y becomes world z
    model: objects/cereal_box.yaml
    pose: {position: [0, 0, 0.15], orientation: {rpy: [1.5707963267948966, 0, 0]}}
planes:
  - id: table
    polygon: [[-0.3, -0.3, 0], [0.3, -0.3, 0], [0.3, 0.3, 0], [-0.3, 0.3, 0]]
obstacles:
  - id: left_neighbour      # 4 cm from the box's -x face
    box: {size: [0.05, 0.30, 0.40]}
    pose: {position: [-0.16, 0, 0.20]}
  - id: right_neighbour     # 4 cm from the box's +x face
    box: {size: [0.05, 0.30, 0.40]}
    pose: {position: [0.16, 0, 0.20]}
expect:
  accessible: true
  direction: "-y"
  sample_index: 4
  retrievable: {"-x": false, "+x": false, "+y": false, "-y": true}
  # Worked out by hand at 0.5 mm: seen along x the box's back face is 7 x 30 cm (140 x 600
  # pixels), wholly behind a neighbour; seen from below its 19 x 7 cm bottom (380 x 140),
  # wholly behind the table.
  occluded_samples: {"-x": 84000, "+x": 84000, "+y": 53200, "-y": 0}
