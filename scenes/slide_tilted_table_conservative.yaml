format: visaccess/scene-1
# Pins: conservative mode with side_tolerance lets a block slide along a slightly tilted
# table (issue 22): slide_tilted_table with conservative: true and side_tolerance 2 mm. A
# pixel counts where its square holds both the environment and the eroded block; the eroded
# bottom stands at least 1.5 mm (three pixels, more than a square's diagonal, 0.71 mm) above
# the table's highest point, so no square holds both.
#
# Geometry (world, metres). Block x in [-0.05, 0.03], |y| <= 0.03, z in [0, 0.12]. The
# table plane z = 0.002 (-0.05 - x) passes through the block's bottom edge at x = -0.05 and
# rises 2 mrad toward -x: 0.5 mm at x = -0.30, the workspace's end; under the block it
# falls away (0.16 mm below its far edge). Wall x in [0.04, 0.06], |y| <= 0.10, z in [0, 0.20].
# - "-x" (from +x: the block leaves toward +x): into the wall, 1 cm away: not retrievable.
# - "+x" (from -x: the block slides toward -x along the table): the table rises up to 0.5 mm
#   into the block's sweep; with the default side_tolerance (contact_tolerance, one pixel)
#   the bottom row of squares holds both (blocked). Eroded by 2 mm sideways, the block's
#   bottom is 2 mm up, 1.5 mm above the table's highest point: retrievable; the fingers (at
#   z in [0.05, 0.07], |y| in [0.045, 0.055]) meet nothing: accessible, sample 0.
# - "-z": lifted off the table, away from the wall: retrievable.
name: slide_tilted_table_conservative
workspace:
  min: [-0.30, -0.15, -0.02]
  max: [ 0.15,  0.15,  0.25]
analysis:
  resolution: 0.0005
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
    polygon: [[-0.30, -0.2, 0.0005], [0.2, -0.2, -0.0005], [0.2, 0.2, -0.0005], [-0.30, 0.2, 0.0005]]
obstacles:
  - id: wall
    box: {size: [0.02, 0.20, 0.20]}
    pose: {position: [0.05, 0, 0.10]}
expect:
  accessible: true
  direction: "+x"
  sample_index: 0
  retrievable: {"-x": false, "+x": true, "-z": true}
