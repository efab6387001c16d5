format: visaccess/object-1
# An 8 x 6 x 12 cm block (x, y, z), deeper along x than a finger is long (6 cm), so side
# grasps end their fingers inside the block's x extent. Accesses: "-x" (from +x) first,
# then "+x" (from -x), then "-z" (from the top). Used by the touching_wall scenes.
id: wall_block
shape:
  box: {size: [0.08, 0.06, 0.12]}
accessibility:
  - name: "-x"
    direction: [-1, 0, 0]
    priority: 3
    contact_curve:
      points: [[0.04, 0, 0]]
      closing: [0, 1, 0]
      samples: 1
  - name: "+x"
    direction: [1, 0, 0]
    priority: 2
    contact_curve:
      points: [[-0.04, 0, 0]]
      closing: [0, 1, 0]
      samples: 1
  - name: "-z"
    direction: [0, 0, -1]
    priority: 1
    contact_curve:
      points: [[0, 0, 0.06]]
      closing: [0, 1, 0]
      samples: 1
