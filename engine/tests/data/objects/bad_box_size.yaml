format: visaccess/object-1
# Breaks: a box size that is not above zero on one axis.
id: box
shape:
  box: {size: [0.1, 0, 0.1]}     # <- line 5, column 9 (`size`): the error
accessibility:
  - name: "-x"
    direction: [-1, 0, 0]
    contact_curve: {points: [[0.05, 0, 0]], closing: [0, 0, 1]}
