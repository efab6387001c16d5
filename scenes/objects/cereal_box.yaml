format: visaccess/object-1
# The paper's cereal box (Fig. 3): four access directions, +-x preferred over +-y.
# Each contact curve runs across the face the gripper meets, the jaws closing across the
# box's 7 cm thickness (local z).
id: cereal_box
shape:
  box: {size: [0.19, 0.30, 0.07]}
accessibility:
  - name: "-x"
    direction: [-1, 0, 0]
    priority: 2
    contact_curve:
      points: [[0.095, -0.12, 0], [0.095, 0.12, 0]]
      closing: [0, 0, 1]
      samples: 9
  - name: "+x"
    direction: [1, 0, 0]
    priority: 2
    contact_curve:
      points: [[-0.095, -0.12, 0], [-0.095, 0.12, 0]]
      closing: [0, 0, 1]
      samples: 9
  - name: "-y"
    direction: [0, -1, 0]
    priority: 1
    contact_curve:
      points: [[-0.07, 0.15, 0], [0.07, 0.15, 0]]
      closing: [0, 0, 1]
      samples: 9
  - name: "+y"
    direction: [0, 1, 0]
    priority: 1
    contact_curve:
      points: [[-0.07, -0.15, 0], [0.07, -0.15, 0]]
      closing: [0, 0, 1]
      samples: 9
