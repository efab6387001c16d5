format: visaccess/object-1
# A 6 x 6 x 8 cm block (x, y, z) with one access: from the top, a single contact point
# at the centre of the top face, the jaws closing along y. Used by the locality,
# thin-obstacle and workspace scenes.
id: small_block
shape:
  box: {size: [0.06, 0.06, 0.08]}
accessibility:
  - name: "-z"
    direction: [0, 0, -1]
    priority: 1
    contact_curve:
      points: [[0, 0, 0.04]]
      closing: [0, 1, 0]
      samples: 1
