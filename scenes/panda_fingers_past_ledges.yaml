format: visaccess/scene-1
# Where only the real finger shape decides: the Panda hand read from its URDF slides its
# fingers past two ledges that stop its box model of the same opening
# (panda_box_fingers_past_ledges, the same scene with grippers/panda_box.yaml).
# A 7 cm block (top at z 0.10) stands between two ledges, 2.5 cm from each of its faces
# along the closing axis (y): each ledge's near face at |y| = 0.060 m, its top at z 0.067,
# 3.3 cm below the block's top. The box fingers are 2.65 cm thick from their inner faces at
# |y| = 0.040 (outer faces at 0.0665) for their whole 4.62 cm length, so their tips (down to
# z 0.0538) come down onto the ledges. The real fingers are that thick only near the palm:
# their outer faces slope in toward the pads (finger.stl: from 2.53 cm at 1.9 cm down the
# finger to 1.4 cm at its tip), to 1.77 cm (|y| = 0.0577) where the ledges begin 3.3 cm
# below the palm, and less below: they pass 2.3 mm clear. Retrieval (up) is free.
# Pins: -z retrievable; the hand fits at all three samples (0 occluded each); the centre one
# (index 1) is chosen.
name: panda_fingers_past_ledges
workspace:
  min: [-0.15, -0.15, -0.02]
  max: [ 0.15,  0.15,  0.35]
analysis:
  resolution: 0.0005
  contact_tolerance: 0.0005
gripper: grippers/panda_hand.yaml
target: block
objects:
  - id: block
    model: objects/ledge_block.yaml
    pose: {position: [0, 0, 0.05]}
planes:
  - id: table
    polygon: [[-0.15, -0.15, 0], [0.15, -0.15, 0], [0.15, 0.15, 0], [-0.15, 0.15, 0]]
obstacles:
  - id: left_ledge          # y 0.06 to 0.10, z 0 to 0.067
    box: {size: [0.10, 0.04, 0.067]}
    pose: {position: [0, 0.08, 0.0335]}
  - id: right_ledge
    box: {size: [0.10, 0.04, 0.067]}
    pose: {position: [0, -0.08, 0.0335]}
expect:
  accessible: true
  direction: "-z"
  sample_index: 1
  retrievable: {"-z": true}
  occluded_samples: {"-z": 0}
  gripper_occluded_samples: {"-z": {0: 0, 1: 0, 2: 0}}
