format: visaccess/object-1
# Breaks: a non-finite number (.nan) as a priority.
id: box
shape:
  box: {size: [0.1, 0.1, 0.1]}
accessibility:
  - name: "-x"
    direction: [-1, 0, 0]
    priority: .nan               # <- line 9: the error
    contact_curve: {points: [[0.05, 0, 0]], closing: [0, 0, 1]}
