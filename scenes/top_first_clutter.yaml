format: visaccess/scene-1
# Pins: paper VII-C's top-first heuristic where it pays: objects stand on a surface among
# lower clutter, so the top of a contact curve is free and its lower samples are not. In
# far mode with contact_order top the first sample tried (the top one) is taken; with
# center, four blocked samples would be tried first (visaccess-bench-modes measures it).
#
# Geometry (world, metres). Tall block |x|, |y| <= 0.03, z in [0, 0.20] on a table
# (tall_block), gripped from +x at (0.03, 0, z_k), z_k = 0.03 + 0.035 k for k = 0..4
# (bottom to top): the fingers pass beside it at |y| in [0.045, 0.055], z_k +- 0.01, the
# palm stays at x in [0.03, 0.06], z_k +- 0.02.
# Clutter: a box at x in [-0.02, 0.02], y in [0.04, 0.07], z in [0, 0.15] beside the block
# (1 cm off its +y face: the block slides out toward +x past it: retrievable).
# - Samples 0-3 (z_k <= 0.135): the +y finger (z from z_k - 0.01 <= 0.125) runs into
#   the clutter's +x face: blocked.
# - Sample 4 (z = 0.17): the fingers (z in [0.16, 0.18]) pass 1 cm above the clutter;
#   the palm's face toward the block (x = 0.03) stays in front of the clutter (x <= 0.02):
#   free, and tried first.
name: top_first_clutter
workspace:
  min: [-0.15, -0.15, -0.02]
  max: [ 0.15,  0.15,  0.25]
analysis:
  resolution: 0.001
  mode: far
  contact_order: top
gripper: grippers/small_parallel.yaml
target: block
objects:
  - id: block
    model: objects/tall_block.yaml
    pose: {position: [0, 0, 0.10]}
planes:
  - id: table
    polygon: [[-0.2, -0.2, 0], [0.2, -0.2, 0], [0.2, 0.2, 0], [-0.2, 0.2, 0]]
obstacles:
  - id: clutter
    box: {size: [0.04, 0.03, 0.15]}
    pose: {position: [0, 0.055, 0.075]}
expect:
  accessible: true
  direction: "-x"
  sample_index: 4
  retrievable: {"-x": true}
