format: visaccess/scene-1
# Pins: with side_tolerance above a pixel square's diagonal, conservative mode no longer
# blocks a block that slides along the table it rests on, nor one lifted along the wall it
# touches (issue 22): touching_wall_conservative with side_tolerance 2 mm (two pixels at
# 1 mm; the diagonal of a square is 1.43 mm).
#
# Geometry as touching_wall: block x in [-0.05, 0.03], |y| <= 0.03, z in [0, 0.12] on the
# table (z = 0); wall x in [0.03, 0.05], |y| <= 0.10, z in [0, 0.20].
# - "-x": the wall is in front of the block's back face: not retrievable (eroded or not).
# - "+x" (pulled toward -x, along the table): the eroded block's bottom is 2 mm above the
#   table, farther than a square's diagonal: retrievable; the fingers (z in [0.05, 0.07])
#   are clear: accessible, sample 0.
# - "-z" (lifted, along the wall): the eroded block's +x face is 2 mm from the wall: free.
name: touching_wall_side_tolerance
workspace:
  min: [-0.15, -0.15, -0.02]
  max: [ 0.15,  0.15,  0.25]
analysis:
  resolution: 0.001
  contact_tolerance: 0.0005
  side_tolerance: 0.002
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
  accessible: true
  direction: "+x"
  sample_index: 0
  retrievable: {"-x": false, "+x": true, "-z": true}
