format: visaccess/object-1
# A 6 x 6 x 12 cm block preferring the top ("-z", priority 2) over the side ("-x", from +x,
# priority 1). Used by plane_blocker_tilted.
id: top_or_side_block
shape:
  box: {size: [0.06, 0.06, 0.12]}
accessibility:
  - name: "-z"
    direction: [0, 0, -1]
    priority: 2
    contact_curve:
      points: [[0, 0, 0.06]]
      closing: [0, 1, 0]
      samples: 1
  - name: "-x"
    direction: [-1, 0, 0]
    priority: 1
    contact_curve:
      points: [[0.03, 0, 0]]
      closing: [0, 1, 0]
      samples: 1
