format: visaccess/object-1
# A valid object whose shape is the STL mesh beside it (relative to this file's folder).
id: cube_stl
shape:
  mesh: cube.stl
accessibility:
  - name: "-x"
    direction: [-1, 0, 0]
    contact_curve: {points: [[0.05, 0, 0]], closing: [0, 0, 1]}
