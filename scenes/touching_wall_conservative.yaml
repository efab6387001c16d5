format: visaccess/scene-1
# Pins where conservative mode blocks what exact geometry lets pass (README, Conservative
# mode): touching_wall with analysis.conservative: true. Every way out slides along a
# surface it touches, and the pixels whose squares hold both that surface and the block
# count: the default side_tolerance (contact_tolerance, 0.5 mm) erodes the block by half a
# pixel, less than a square's diagonal (1.43 mm at 1 mm), so a square still holds both.
# touching_wall_side_tolerance is the same scene with side_tolerance 2 mm: it slides.
#
# Geometry as touching_wall: block x in [-0.05, 0.03], |y| <= 0.03, z in [0, 0.12] on the
# table (z = 0); wall x in [0.03, 0.05], |y| <= 0.10, z in [0, 0.20].
# - "-x": the wall is in front of the block's back face, as in plain mode: not retrievable.
# - "+x" (pulled toward -x, along the table): the table seen edge-on lies in the bottom row
#   of squares, under the eroded block's back face 8 cm behind its near edge, 0.5 mm up (61
#   samples: the squares of that row the back face reaches): not retrievable (the
#   coincident wall face alone would stay a contact: flat, depth bounds exact).
# - "-z" (lifted, along the wall): the squares of the column on x = 0.03 hold the wall's top
#   (z = 0.20) and the eroded block's bottom face (z = 0, 0.5 mm in from x = 0.03): not
#   retrievable.
# Nothing is accessible; compare --exact lists these as false rejects of the mode.
name: touching_wall_conservative
workspace:
  min: [-0.15, -0.15, -0.02]
  max: [ 0.15,  0.15,  0.25]
analysis:
  resolution: 0.001
  contact_tolerance: 0.0005
  conservative: true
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
  accessible: false
  retrievable: {"-x": false, "+x": false, "-z": false}
