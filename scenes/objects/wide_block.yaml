format: visaccess/object-1
# A 12 x 12 x 10 cm block (x, y, z): wider along the closing axis (y) than the
# small_parallel gripper opens (9 cm). Used by gripper_too_narrow.
id: wide_block
shape:
  box: {size: [0.12, 0.12, 0.10]}
accessibility:
  - name: "-z"
    direction: [0, 0, -1]
    priority: 1
    contact_curve:
      points: [[-0.03, 0, 0.05], [0.03, 0, 0.05]]
      closing: [0, 1, 0]
      samples: 3
