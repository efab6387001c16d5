format: visaccess/object-1
# Breaks: a contact curve of one point (a single contact point) with `samples: 3`; only 1
# is allowed there. The error is at line 12, column 7.
id: bad_point_samples
shape:
  box: {size: [0.1, 0.1, 0.1]}
accessibility:
  - name: "-z"
    direction: [0, 0, -1]
    contact_curve:
      points: [[0, 0, 0.05]]
      samples: 3                 # <- line 12
      closing: [0, 1, 0]
