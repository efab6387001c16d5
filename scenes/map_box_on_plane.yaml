format: visaccess/scene-1
# Pins: an accessibility map whose free set is known in closed form (issue 25): a block
# resting on a plane, alone, with a side tolerance. engine/tests/test_access_map.cpp maps it
# over the sphere and checks every direction more than 0.5 deg from the boundary against
# the formula below.
#
# Geometry (world, metres). Block |x|, |y| <= 0.03, z in [0, 0.12] on the plane z = 0 (the
# polygon reaches past the workspace, so the environment is the plane clipped to the
# workspace: |x|, |y| <= 0.1). side_tolerance s = 4 mm (below half the
# gripper's 1 cm finger thickness, which it erodes too), plain counting.
#
# The closed form. Let w = -d be the way out (d the access direction), unit. Erosion across
# d by s moves each face plane n.x = h to n.x = h - s |n - (n.d) d| (formats.md,
# world/side_erosion.hpp; exact for a box: three faces meet at each corner), so the tested
# body is the box |x| <= 0.03 - s sqrt(1 - w_x^2), |y| <= 0.03 - s sqrt(1 - w_y^2),
# z0 = s sqrt(1 - w_z^2) <= z <= 0.12 - z0. A back-face sample at p is occluded when the
# plane meets p + t w for some t above the contact tolerance inside the clip region.
# - w_z >= 0 (leaving upward or horizontally): p + t w never comes below p_z >= z0 > 0:
#   FREE. (Without erosion the horizontal band would be edge-on contact; with it, the
#   eroded bottom passes 4 mm above the plane.)
# - w_z < 0: p + t w reaches z = 0 at t = p_z / |w_z| (above the tolerance: p_z >= z0 = 4 mm)
#   and there lies at p_xy + p_z cot(beta) h, beta the angle below the horizon, h the unit
#   horizontal part of w. Every body point's line passes a back face, so the hits are the
#   eroded box's shadow along w: its bottom rectangle R swept by h cot(beta) z for z in
#   [z0, 0.12 - z0]. BLOCKED exactly when that shadow meets the clip square, i.e. when the
#   segment {h z cot(beta)} meets the box C (-) R = [-0.1 - R.x1, 0.1 - R.x0] x (same in y).
#   Steeply downward the shadow lies under the block: blocked. Within about 1.8 deg below
#   the horizon (z0 cot(beta) > 0.1 + 0.026) the shadow starts beyond the workspace: the
#   target leaves sideways and slightly downward, FREE; the band is wider toward the
#   square's corners.
# The stored access: "-z" (lifted, w = +z) and the four sides (w horizontal): all free.
# The gripper: from above onto the top face, and from each side at mid-height (fingers
# at z in [0.05, 0.07], 5 cm above the plane): accessible; "-z" chosen (priority 3).
name: map_box_on_plane
workspace:
  min: [-0.1, -0.1, -0.02]
  max: [ 0.1,  0.1,  0.16]
analysis:
  resolution: 0.001
  contact_tolerance: 0.0005
  side_tolerance: 0.004
gripper: grippers/small_parallel.yaml
target: block
objects:
  - id: block
    model: objects/five_way_block.yaml
    pose: {position: [0, 0, 0.06]}
planes:
  - id: table
    polygon: [[-0.3, -0.3, 0], [0.3, -0.3, 0], [0.3, 0.3, 0], [-0.3, 0.3, 0]]
expect:
  accessible: true
  direction: "-z"
  sample_index: 0
  retrievable: {"-z": true, "-x": true, "+x": true, "-y": true, "+y": true}
  direction_accessible: {"-z": true, "-x": true, "+x": true, "-y": true, "+y": true}
  occluded_samples: {"-z": 0, "-x": 0, "+x": 0, "-y": 0, "+y": 0}
  gripper_occluded_samples: {"-z": {0: 0}, "-x": {0: 0}, "+x": {0: 0}, "-y": {0: 0}, "+y": {0: 0}}
