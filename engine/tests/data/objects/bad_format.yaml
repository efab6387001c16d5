format: visaccess/scene-1      # <- line 1: the error (an object file must say visaccess/object-1)
# Breaks: the wrong format string.
id: box
shape:
  box: {size: [0.1, 0.1, 0.1]}
accessibility:
  - name: "-x"
    direction: [-1, 0, 0]
    contact_curve: {points: [[0.05, 0, 0]], closing: [0, 0, 1]}
