format: visaccess/scene-1
# Pins: the gripper-object overlap of paper VII-A, Fig. 9: two accessible directions of
# equal priority, one letting the fingers in only 15 % of their length, the other 50 %;
# with quality the 50 % one is chosen although it is tried second.
#
# Geometry (world, metres). Block |x|, |y| <= 0.03, z in [0, 0.12] on a table (tie_block;
# the scene's priorities lift "-z" to 1, so all three accesses tie and keep file order:
# "-z", "+x", "-x"). Fingers: 6 cm long, inner faces 9 cm apart, 1 cm thick, 2 cm wide;
# jaws along y. Contact tolerance 0.5 mm; stand-offs bisected in steps of
# 0.06 / 64 = 0.9375 mm (the first step at or below the 1 mm pixel).
# - "-z" (from the top, contact (0, 0, 0.12), D = 0.12): the +y finger (|y| in
#   [0.045, 0.055], x in [-0.01, 0.01]) meets a ledge under z = 0.1107 (y in [0.04, 0.06],
#   x in [-0.015, 0.015], z in [0.075, 0.1107]). Its tip (z = 0.06 + s) is free once
#   0.06 + s >= 0.1107 - 0.0005, s >= 50.2 mm: the first free step is 54 x 0.9375 =
#   50.625 mm, overlap (0.06 - 0.050625) / 0.06 = 15.6 %.
# - "+x" (from -x, contact (-0.03, 0, 0.06), D = 0.06): the -y finger (y in
#   [-0.055, -0.045], z in [0.05, 0.07]) meets a post's -x face at x = 0 (x in [0, 0.025],
#   y in [-0.06, -0.04], z in [0, 0.08]). Its tip (x = 0.03 - s) is free once s >= 29.5 mm:
#   the first free step is 32 x 0.9375 = 30 mm, overlap min(0.03, 0.06) / 0.06 = 50 %.
#   The ledge is 5 mm above the side fingers (z <= 0.07), the post below the top fingers'
#   reach there (their tips stay above z = 0.11).
# - "-x" (from +x): a wall at x in [0.06, 0.08] stops the block being pulled out toward
#   +x: not retrievable.
# The chosen access: "+x", overlap 50 %, stand-off 30 mm.
name: quality_fig9
workspace:
  min: [-0.15, -0.15, -0.02]
  max: [ 0.15,  0.15,  0.25]
analysis:
  resolution: 0.001
  quality: true
  priorities: {"-z": 1}
gripper: grippers/small_parallel.yaml
target: block
objects:
  - id: block
    model: objects/tie_block.yaml
    pose: {position: [0, 0, 0.06]}
planes:
  - id: table
    polygon: [[-0.2, -0.2, 0], [0.2, -0.2, 0], [0.2, 0.2, 0], [-0.2, 0.2, 0]]
obstacles:
  - id: ledge               # over the top grasp's +y finger
    box: {size: [0.03, 0.02, 0.0357]}
    pose: {position: [0, 0.05, 0.09285]}
  - id: post                # beside the side grasp's -y finger
    box: {size: [0.025, 0.02, 0.08]}
    pose: {position: [0.0125, -0.05, 0.04]}
  - id: wall                # behind the block on +x
    box: {size: [0.02, 0.16, 0.15]}
    pose: {position: [0.07, 0, 0.075]}
expect:
  accessible: true
  direction: "+x"
  sample_index: 0
  overlap: [0.49, 0.51]
  direction_overlap: {"-z": [0.14, 0.17], "+x": [0.49, 0.51]}
  direction_accessible: {"-z": true, "+x": true, "-x": false}
  retrievable: {"-x": false}
