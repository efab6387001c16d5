format: visaccess/object-1
# A slim block, 20 x 6 x 12 cm (x, y, z), gripped from the top across its 6 cm width.
# Five samples along the top ridge, 4 cm apart: x = -0.08, -0.04, 0, 0.04, 0.08 (object
# frame), so the centre order tries 2, 1, 3, 0, 4. Used by gripper_blocked_center.
id: slim_block
shape:
  box: {size: [0.20, 0.06, 0.12]}
accessibility:
  - name: "-z"
    direction: [0, 0, -1]
    priority: 1
    contact_curve:
      points: [[-0.08, 0, 0.06], [0.08, 0, 0.06]]
      closing: [0, 1, 0]
      samples: 5
