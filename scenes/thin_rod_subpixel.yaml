format: visaccess/scene-1
# Pins the plain mode's known miss (README, Conservative mode): a rod 0.3 mm thick, 0.3 of
# a pixel at 1 mm, crosses 7 cm above a block between two columns of pixel centres. Both
# oracles sample centres only, so both call the block free; the exact geometry does not
# (compare --exact lists the false accepts). thin_rod_subpixel_conservative is its twin.
#
# Geometry (world, metres). Block |x|, |y| <= 0.03, z in [0, 0.08] on a table. Rod
# x in [0.0001, 0.0004], |y| <= 0.10, z in [0.14985, 0.15015]. Looking down, the grid's
# columns have centres at x = -0.15 + (i + 0.5) 0.001, i.e. at -0.0005 and 0.0005 around
# the rod: no centre falls inside it.
# - "-z" (the only access): retrievable (the rod is missed); the gripper from above (palm
#   13 cm along y, over the rod) misses it too: accessible at sample 0.
name: thin_rod_subpixel
workspace:
  min: [-0.15, -0.15, -0.02]
  max: [ 0.15,  0.15,  0.25]
analysis:
  resolution: 0.001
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
  accessible: true
  direction: "-z"
  sample_index: 0
  retrievable: {"-z": true}
