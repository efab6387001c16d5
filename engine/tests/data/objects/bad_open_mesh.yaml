format: visaccess/object-1
# Breaks: the shape mesh is not closed (open_cube.obj lacks its top face).
id: open
shape:
  mesh: open_cube.obj          # <- line 5: the error
accessibility:
  - name: "-x"
    direction: [-1, 0, 0]
    contact_curve: {points: [[0.05, 0, 0]], closing: [0, 0, 1]}
