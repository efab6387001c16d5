format: visaccess/object-1
# A 6 x 6 x 12 cm block whose accesses are listed out of priority order: "-z" (priority 0)
# first, then "+x" and "-x" tied at priority 1. Used by priority_ties_file_order.
id: tie_block
shape:
  box: {size: [0.06, 0.06, 0.12]}
accessibility:
  - name: "-z"
    direction: [0, 0, -1]
    priority: 0
    contact_curve:
      points: [[0, 0, 0.06]]
      closing: [0, 1, 0]
      samples: 1
  - name: "+x"
    direction: [1, 0, 0]
    priority: 1
    contact_curve:
      points: [[-0.03, 0, 0]]
      closing: [0, 1, 0]
      samples: 1
  - name: "-x"
    direction: [-1, 0, 0]
    priority: 1
    contact_curve:
      points: [[0.03, 0, 0]]
      closing: [0, 1, 0]
      samples: 1
