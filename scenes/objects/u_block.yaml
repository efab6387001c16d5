format: visaccess/object-1
# A U-shaped block from a mesh file (../meshes/u_block.obj), 8 x 8 x 7 cm, its notch
# (x in [-0.01, 0.04], y in [-0.02, 0.02]) open toward +x. Four accesses of distinct
# priority: "-x" (from +x, into the notch), "+y" (from -y), "+x" (from -x, onto the
# base), "-z" (from the top, onto the base).
id: u_block
shape:
  mesh: ../meshes/u_block.obj
accessibility:
  - name: "-x"
    direction: [-1, 0, 0]
    priority: 4
    contact_curve:
      points: [[0.04, 0.03, 0]]      # the tip of the +y arm
      closing: [0, 0, 1]
      samples: 1
  - name: "+y"
    direction: [0, 1, 0]
    priority: 3
    contact_curve:
      points: [[0, -0.04, 0]]
      closing: [1, 0, 0]
      samples: 1
  - name: "+x"
    direction: [1, 0, 0]
    priority: 2
    contact_curve:
      points: [[-0.04, 0, 0]]
      closing: [0, 1, 0]
      samples: 1
  - name: "-z"
    direction: [0, 0, -1]
    priority: 1
    contact_curve:
      points: [[-0.025, 0, 0.035]]
      closing: [0, 1, 0]
      samples: 1
