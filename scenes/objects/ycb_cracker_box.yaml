format: visaccess/object-1
# The YCB object set's 003 cracker box (the paper's cereal box, for real): its scanned mesh as
# the dataset ships it (scenes/real/README.md, CC BY 4.0), in the dataset's own frame, which is
# not centred on the box: x -0.0488..0.0230 (the thin side, 6.27 cm across its faces' middles),
# y -0.0962..0.0679 (16.0 cm), z -0.0032..0.2102 (21.3 cm, standing), each axis within 0.8 deg
# of the box's (scripts/fit-real-fixtures meshes). The object frame is the mesh's frame, so the
# contact curves below are written in it: on the faces' middles, 0.3 mm outside the scan's
# highest point there (its faces are wavy to about 2 mm), through the centre line
# x = -0.0129, y = -0.0141.
#
# Four accesses, as cereal_box's: "-y" and "+y" (priority 2) meet the narrow faces (y = 0.0663
# and -0.0957 at their middles), "-z" and "+z" (priority 1) the top (z = 0.2102) and the bottom
# (z = -0.0032); every curve's jaws close along x, across the 6.27 cm thin side.
id: ycb_cracker_box
shape:
  mesh: ../real/meshes/003_cracker_box_textured.obj
accessibility:
  - name: "-y"
    direction: [0, -1, 0]
    priority: 2
    contact_curve:
      points: [[-0.0129, 0.0666, 0.03], [-0.0129, 0.0666, 0.18]]
      closing: [1, 0, 0]
      samples: 9
  - name: "+y"
    direction: [0, 1, 0]
    priority: 2
    contact_curve:
      points: [[-0.0129, -0.0960, 0.03], [-0.0129, -0.0960, 0.18]]
      closing: [1, 0, 0]
      samples: 9
  - name: "-z"
    direction: [0, 0, -1]
    priority: 1
    contact_curve:
      points: [[-0.0129, -0.0741, 0.2105], [-0.0129, 0.0459, 0.2105]]
      closing: [1, 0, 0]
      samples: 9
  - name: "+z"
    direction: [0, 0, 1]
    priority: 1
    contact_curve:
      points: [[-0.0129, -0.0741, -0.0035], [-0.0129, 0.0459, -0.0035]]
      closing: [1, 0, 0]
      samples: 9
