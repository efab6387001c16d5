format: visaccess/object-1
# Breaks: `samples: 0` (at least 1).
id: box
shape:
  box: {size: [0.1, 0.1, 0.1]}
accessibility:
  - name: "-x"
    direction: [-1, 0, 0]
    contact_curve:
      points: [[0.05, -0.04, 0], [0.05, 0.04, 0]]
      closing: [0, 0, 1]
      samples: 0                 # <- line 12: the error
