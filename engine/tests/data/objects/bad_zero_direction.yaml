format: visaccess/object-1
# Breaks: a zero-length access direction.
id: box
shape:
  box: {size: [0.1, 0.1, 0.1]}
accessibility:
  - name: "-x"
    direction: [0, 0, 0]         # <- line 8: the error
    contact_curve: {points: [[0.05, 0, 0]], closing: [0, 0, 1]}
