format: visaccess/object-1
# A hexagonal prism from a mesh file (../meshes/hex_prism.obj): circumradius 4 cm,
# 6.93 cm across the flats (y), 10 cm tall (z). One access: from the top, a single
# contact point at the centre of the top cap, the jaws closing across the flats.
id: hex_prism
shape:
  mesh: ../meshes/hex_prism.obj
accessibility:
  - name: "-z"
    direction: [0, 0, -1]
    priority: 1
    contact_curve:
      points: [[0, 0, 0.05]]
      closing: [0, 1, 0]
      samples: 1
