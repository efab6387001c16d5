format: visaccess/scene-1
# panda_fingers_past_ledges with the Panda hand's box model (grippers/panda_box.yaml): the same
# opening, but fingers 2.65 cm thick from their inner faces (|y| = 0.040) to their tips, so
# each tip comes down 6.5 mm onto a ledge (its near face at |y| = 0.060, its top at z 0.067,
# the tips at 0.0538) where the real fingers, sloping in toward their pads, pass 2.3 mm clear.
# Pins, worked out by hand at 0.5 mm (edges on pixel boundaries): retrievable; at each sample
# each finger's tip face (its back face along -z: 2.1 x 2.65 cm) is hidden behind the ledge's
# top where it overlaps it, 2.1 cm (42 pixels) by 0.65 cm (13 pixels), 546 samples a finger,
# 1092 in all; nothing else of the gripper meets anything (its palm rests on the block's top).
# No sample is accessible.
name: panda_box_fingers_past_ledges
workspace:
  min: [-0.15, -0.15, -0.02]
  max: [ 0.15,  0.15,  0.35]
analysis:
  resolution: 0.0005
  contact_tolerance: 0.0005
gripper: grippers/panda_box.yaml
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
  accessible: false
  retrievable: {"-z": true}
  direction_accessible: {"-z": false}
  occluded_samples: {"-z": 0}
  gripper_occluded_samples: {"-z": {0: 1092, 1: 1092, 2: 1092}}
