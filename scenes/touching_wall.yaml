format: visaccess/scene-1
# Pins: face-to-face contact is not collision. A block stands on a table with its +x face
# flat against a wall (zero gap); it is retrievable away from the wall and upward, thanks
# to the contact tolerance (0.5 mm), and not toward the wall.
#
# Geometry (world, metres). Block x in [-0.05, 0.03], |y| <= 0.03, z in [0, 0.12]; wall
# x in [0.03, 0.05], |y| <= 0.10, z in [0, 0.20]: the wall's -x face is the block's +x face.
# - "-x" (priority 3; pulled toward +x): the wall is 8 cm in front of the block's back
#   face (x = -0.05): not retrievable.
# - "+x" (priority 2; pulled toward -x): the back face is x = 0.03, where the wall's face
#   lies at the same depth: contact, not an occluder: retrievable. The gripper comes from
#   -x onto (-0.05, 0, 0.06): fingers at |y| in [0.045, 0.055] end at x = 0.01, 2 cm short
#   of the wall; the palm face rests on the block: accessible, chosen.
# - "-z" (priority 1; lifted): the wall's footprint (x >= 0.03) only borders the block's
#   (x <= 0.03), on a pixel edge; the bottom face rests on the table: retrievable.
# A companion with contact_tolerance: 0 is deliberately not pinned: coplanar faces at
# equal depth are a depth fight. wall_overlap_beyond_tolerance pins the other side.
name: touching_wall
workspace:
  min: [-0.15, -0.15, -0.02]
  max: [ 0.15,  0.15,  0.25]
analysis:
  resolution: 0.001
  contact_tolerance: 0.0005
gripper: grippers/small_parallel.yaml
target: block
objects:
  - id: block
    model: objects/wall_block.yaml
    pose: {position: [-0.01, 0, 0.06]}
planes:
  - id: table
    polygon: [[-0.2, -0.2, 0], [0.2, -0.2, 0], [0.2, 0.2, 0], [-0.2, 0.2, 0]]
obstacles:
  - id: wall
    box: {size: [0.02, 0.20, 0.20]}
    pose: {position: [0.04, 0, 0.10]}
expect:
  accessible: true
  direction: "+x"
  sample_index: 0
  retrievable: {"-x": false, "+x": true, "-z": true}
