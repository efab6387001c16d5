format: visaccess/scene-1
# Pins: the analysis does not depend on the scene being axis-aligned. This is
# paper_cereal_box with the whole scene turned 30 degrees about the world z axis (the
# table too; the workspace, always axis-aligned, is the paper's). The box's pose is given
# as a quaternion, q = qz(30 deg) * qx(90 deg) = [0.6830127, 0.1830127, 0.1830127, 0.6830127]
# (xyzw), the neighbours' as rpy yaw 30 deg at (+-0.16 cos 30, +-0.16 sin 30, 0.20).
#
# Expected: the same answer as the unrotated scene, since every relation is unchanged.
# - "-x" is now world (-cos 30, -sin 30, 0), "+x" its opposite: pulling the box out
#   sideways (4 cm gap) runs into a neighbour, which covers the box's footprint: both
#   not retrievable. Their grids are not aligned with any face: the answer must not care.
# - "+y" is world +z (from below): the table covers the box's top-face footprint in front
#   of it: not retrievable.
# - "-y" is world -z (from the top): free; the jaws close across the 7 cm thickness with
#   1 cm to spare each side, the palm (4 cm along the box's 19 cm length) stays 11.5 cm
#   from the neighbours at every sample, so the centre sample (4 of 9) is chosen.
name: rotated_paper_cereal_box
workspace:
  min: [-0.30, -0.30, -0.02]
  max: [ 0.30,  0.30,  0.58]
analysis:
  resolution: 0.0005
  contact_tolerance: 0.0005
gripper: grippers/small_parallel.yaml
target: cereal_box
objects:
  - id: cereal_box
    model: objects/cereal_box.yaml
    pose: {position: [0, 0, 0.15], orientation: {xyzw: [0.6830127018922194, 0.18301270189221933, 0.18301270189221933, 0.6830127018922194]}}
planes:
  - id: table                 # the paper's 60 x 60 cm table, turned 30 degrees
    polygon: [[-0.1098076211, -0.4098076211, 0], [0.4098076211, -0.1098076211, 0],
              [0.1098076211, 0.4098076211, 0], [-0.4098076211, 0.1098076211, 0]]
obstacles:
  - id: left_neighbour
    box: {size: [0.05, 0.30, 0.40]}
    pose: {position: [-0.1385640646, -0.08, 0.20], orientation: {rpy: [0, 0, 0.5235987755982988]}}
  - id: right_neighbour
    box: {size: [0.05, 0.30, 0.40]}
    pose: {position: [0.1385640646, 0.08, 0.20], orientation: {rpy: [0, 0, 0.5235987755982988]}}
expect:
  accessible: true
  direction: "-y"
  sample_index: 4
  retrievable: {"-x": false, "+x": false, "+y": false, "-y": true}
