format: visaccess/object-1
# A 6 x 6 x 12 cm block (x, y, z) with three accesses of distinct priority:
# "-x" (gripper from +x) first, then "-z" (from the top), then "-y" (from +y).
# The jaws always close across a 6 cm side. Used by far_mode and near_mode.
id: block_three_ways
shape:
  box: {size: [0.06, 0.06, 0.12]}
accessibility:
  - name: "-x"
    direction: [-1, 0, 0]
    priority: 3
    contact_curve:
      points: [[0.03, 0, 0]]
      closing: [0, 1, 0]
      samples: 1
  - name: "-z"
    direction: [0, 0, -1]
    priority: 2
    contact_curve:
      points: [[-0.02, 0, 0.06], [0.02, 0, 0.06]]
      closing: [0, 1, 0]
      samples: 3
  - name: "-y"
    direction: [0, -1, 0]
    priority: 1
    contact_curve:
      points: [[0, 0.03, 0]]
      closing: [1, 0, 0]
      samples: 1
