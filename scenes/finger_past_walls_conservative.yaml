format: visaccess/scene-1
# Pins: conservative mode with side_tolerance lets fingers slide past walls (issue 22):
# finger_past_walls with conservative: true. The eroded fingers stand 1 mm (+y, two pixels)
# and 3 mm (-y) clear of the walls, more than a pixel square's diagonal (0.71 mm): no square
# holds both a wall and a finger.
#
# Geometry (world, metres). Block x in [-0.10, 0.10], |y| <= 0.03, z in [0, 0.12] on the
# table z = 0 (slim_block: "-z" only, samples on its top ridge at x = -0.08 ... 0.08).
# From the top the fingers are at |y| in [0.045, 0.055], x within 1 cm of the sample, from
# the ridge (z = 0.12) down to z = 0.06; the palm is above z = 0.12.
# Walls under the palm, x in [-0.12, 0.12], z in [0, 0.10]:
#   +y wall: y >= 0.054, 1 mm (s/2) inside the +y finger's outer face (0.055);
#   -y wall: y <= -0.056, 1 mm (s/2) outside the -y finger's outer face (-0.055).
# - The block leaves upward, 2.4 cm from either wall: retrievable.
# - Every sample: the +y finger's column holds the +y wall's top (z = 0.10) 4 cm above its
#   tips; with side_tolerance 0 that blocks every sample (two pixel columns at 0.5 mm). Eroded
#   by 2 mm sideways, the finger's outer face is at 0.053, 1 mm clear of the wall: free, and
#   the centre sample (2) is the first tried: accessible.
name: finger_past_walls_conservative
workspace:
  min: [-0.20, -0.20, -0.02]
  max: [ 0.20,  0.20,  0.30]
analysis:
  resolution: 0.0005
  contact_tolerance: 0.0005
  side_tolerance: 0.002
  conservative: true
gripper: grippers/small_parallel.yaml
target: block
objects:
  - id: block
    model: objects/slim_block.yaml
    pose: {position: [0, 0, 0.06]}
planes:
  - id: table
    polygon: [[-0.25, -0.25, 0], [0.25, -0.25, 0], [0.25, 0.25, 0], [-0.25, 0.25, 0]]
obstacles:
  - id: wall_plus_y
    box: {size: [0.24, 0.02, 0.10]}
    pose: {position: [0, 0.064, 0.05]}
  - id: wall_minus_y
    box: {size: [0.24, 0.02, 0.10]}
    pose: {position: [0, -0.066, 0.05]}
expect:
  accessible: true
  direction: "-z"
  sample_index: 2
  retrievable: {"-z": true}
