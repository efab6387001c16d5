format: visaccess/object-1
# Breaks: the shape mesh names a file that does not exist.
id: missing
shape:
  mesh: no_such_mesh.obj       # <- line 5: the error
accessibility:
  - name: "-x"
    direction: [-1, 0, 0]
    contact_curve: {points: [[0.05, 0, 0]], closing: [0, 0, 1]}
