format: visaccess/scene-1
# Pins: conservative mode sees what pixel centres miss. thin_rod_subpixel with
# analysis.conservative: true: the rod (x in [0.0001, 0.0004], between two columns of
# centres) lies in the square of the column x in [0, 0.001] only, and the block's bottom face
# lies under that square, 15 cm behind the rod: every sample of that column is occluded
# (about 62 rows of the block's 6 cm, a few more where the bottom's two triangles share a
# square: 65). compare --exact: no false accept in either oracle.
# - "-z" (the only access): not retrievable, so nothing is accessible.
name: thin_rod_subpixel_conservative
workspace:
  min: [-0.15, -0.15, -0.02]
  max: [ 0.15,  0.15,  0.25]
analysis:
  resolution: 0.001
  conservative: true
gripper: grippers/small_parallel.yaml
target: block
objects:
  - id: block
    model: objects/small_block.yaml
    pose: {position: [0, 0, 0.04]}
planes:
  - id: table
    polygon: [[-0.2, -0.2, 0], [0.2, -0.2, 0], [0.2, 0.2, 0], [-0.2, 0.2, 0]]
obstacles:
  - id: rod
    box: {size: [0.0003, 0.20, 0.0003]}
    pose: {position: [0.00025, 0, 0.15]}
expect:
  accessible: false
  retrievable: {"-z": false}
