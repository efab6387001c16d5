format: visaccess/scene-1
# Pins: point-cloud obstacles (binary PLY) in the octree block the way solid ones do. The
# paper scene (paper_cereal_box) with its two neighbours replaced by what a sensor sees of
# them: their inner faces, sampled every 4 mm (scenes/clouds/paper_walls.ply, written by
# scripts/make-fixture-clouds).
#
# Geometry (world, metres). Box |x| <= 0.095, |y| <= 0.035, z in [0, 0.30] on the table.
# Points on x = -0.135 and x = +0.135 (4 cm from the box's side faces), |y| <= 0.15,
# z in [0, 0.40]. Their distance to the box's centre (0, 0, 0.15) is 0.135 to 0.30 m, so
# the octree emits 8 mm cells within 0.20 m and 16 mm cells beyond: slabs around x = +-0.135
# reaching at most 16 mm inward (to x = +-0.128 at the 8 mm level, +-0.120 at 16 mm), still
# 2.5 cm clear of the box.
# - "-x" and "+x" (priority 2): pulling the box out sideways meets a slab: not retrievable.
# - "+y" (from below): the table blocks it.
# - "-y" (from the top): free, the gripper fits at every sample: the centre sample (4) is chosen.
name: points_walls_ply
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
    pose: {position: [0, 0, 0.15], orientation: {rpy: [1.5707963267948966, 0, 0]}}
planes:
  - id: table
    polygon: [[-0.3, -0.3, 0], [0.3, -0.3, 0], [0.3, 0.3, 0], [-0.3, 0.3, 0]]
obstacles:
  - id: neighbour_faces
    points: clouds/paper_walls.ply
octree:
  resolution: 0.004
  levels:
    - {within: 0.10, cell: 0.004}
    - {within: 0.20, cell: 0.008}
    - {cell: 0.016}
expect:
  accessible: true
  direction: "-y"
  sample_index: 4
  retrievable: {"-x": false, "+x": false, "+y": false, "-y": true}
