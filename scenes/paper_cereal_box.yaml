format: visaccess/scene-1
# The paper's Figs. 4 and 5: a cereal box standing on a table between two neighbours.
# Pins: -x and +x are blocked by the neighbours (pulling the box out sideways would hit
# them); +y (from below) is rejected by the table; -y (from the top) is free, and the
# gripper fits at every sample, so the centre sample (index 4 of 9) is chosen.
name: paper_cereal_box
workspace:
  min: [-0.30, -0.30, -0.02]
  max: [ 0.30,  0.30,  0.58]
analysis:
  resolution: 0.0005
  contact_tolerance: 0.0005
gripper: grippers/small_parallel.yaml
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
