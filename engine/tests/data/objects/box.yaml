format: visaccess/object-1
# A valid 10 cm box with one access instance of 3 samples; the base of the scenes that
# test_loading writes. Breaks nothing.
id: box
shape:
  box: {size: [0.1, 0.1, 0.1]}
accessibility:
  - name: "-x"
    direction: [-1, 0, 0]
    priority: 1
    contact_curve:
      points: [[0.05, -0.04, 0], [0.05, 0.04, 0]]
      closing: [0, 0, 1]
      samples: 3
