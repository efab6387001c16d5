format: visaccess/object-1
# A 6 x 6 x 20 cm block (x, y, z) gripped from the side (+x, travelling -x) at five heights:
# the contact curve runs up the +x face, bottom to top, so sample k sits at object z
# -0.07 + 0.035 k (world z 0.03 .. 0.17 standing on a table). Used by contact_order_*.
id: tall_block
shape:
  box: {size: [0.06, 0.06, 0.20]}
accessibility:
  - name: "-x"
    direction: [-1, 0, 0]
    priority: 1
    contact_curve:
      points: [[0.03, 0, -0.07], [0.03, 0, 0.07]]
      closing: [0, 1, 0]
      samples: 5
