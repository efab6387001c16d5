format: visaccess/object-1
# Breaks: the closing axis is parallel to the access direction (both along x).
id: box
shape:
  box: {size: [0.1, 0.1, 0.1]}
accessibility:
  - name: "-x"
    direction: [-1, 0, 0]
    contact_curve:
      points: [[0.05, -0.04, 0], [0.05, 0.04, 0]]
      closing: [1, 0, 0]         # <- line 11: the error
