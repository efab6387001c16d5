format: visaccess/scene-1
# Pins: a real Kinect capture (PCL's test/milk_cartoon_all_small_clorox.pcd, BSD-3-Clause,
# PointCloudLibrary/pcl @1fdb03883eab): a half-gallon milk carton on a carpet floor between a
# detergent bottle and a bleach bottle. The pipeline of paper III on real, noisy range data:
# one real neighbour blocks one way out, the others are free. Every number below is printed by
# scripts/fit-real-fixtures (milk), from the shipped files (scenes/real/README.md).
#
# Frame. The cloud is in the Kinect's optical frame (z forward, x right, y down; 640 x 480,
# fx = fy = 525, 241,407 finite points). The floor: RANSAC (5 mm) then least squares on its
# inliers to a fixed point, n = (0.006566, -0.822355, -0.568938), d = -0.463277 (186,077
# inliers, rms 1.7 mm): world z is n (toward the sensor), the sensor 0.463 m above the floor.
# The carton (milk.pcd, its 13,704 points) shows two walls: two perpendicular vertical planes
# fitted jointly (5483 and 3448 points, rms 1.5 and 1.4 mm; fitted freely they meet at 87.1
# deg) meet at the corner nearest the sensor. World x runs along the wall seen on the right
# (the longer one: 0.0991 m, 99th percentile of its points' distance from the corner), y
# across it (0.0959 m), origin on the floor under the footprint's centre. The top is the
# highest carton point, 0.255 m (the opened gable; 99.5 % of the points lie below 0.245).
# So the box is 0.0991 x 0.0959 x 0.255 at (0, 0, 0.1275); the sensor is at (-0.42, -0.62,
# 0.46), 0.75 m away, 24.7 deg above the horizontal, and sees the -x and -y faces.
#
# Capture. visaccess's own RANSAC finds the floor 1.28 mrad off world z, within 0.37 mm of
# z = 0 over the workspace (194,475 inliers at 8 mm; 5 mm would leave floor points 5-6 mm up,
# depth quantisation at 1 m, in the -y sweep). object_margin 0.016 is the least that takes every
# milk.pcd point (the Kinect smears the carton's silhouette edges up to 15.5 mm beyond the box;
# at 0.006 they are left in front of the -x and -y faces and block +x and +y). 13,549 points are
# the carton's (object_points; 13,483 at margin 0.006), 33,383 go into the octree.
#
# Neighbours (world, their visible fronts). The detergent bottle: x -0.300..-0.188, y
# -0.082..-0.019, up to 0.211 m (10,616 points), 0.139 m from the carton's -x face. The bleach
# bottle: x 0.075..0.191, y -0.281..-0.175, up to 0.265 m (13,432 points), 0.133 m away. The
# workspace holds both. Access directions are the gripper's travel; the carton leaves opposite.
# - "-z": the carton leaves upward: nothing above it (the sensor saw 97 % of that space free).
# - "+x": it slides toward -x into the detergent bottle, whose front overlaps the carton's
#   y range by 2.9 cm (68 cells in the sweep): not retrievable. The one real neighbour block.
# - "-x": it slides toward +x: nothing (71 % of the sweep seen free, 24 % hidden behind the carton).
# - "+y": it slides toward -y, the sensor's side: the bleach bottle starts 2.6 cm beyond the
#   carton's +x face: free (94 % seen free).
# - "-y": it slides toward +y, behind the carton: free, but only 43 % of that sweep was seen
#   (47 % hidden behind the carton): free partly because unseen.
# The floor under the sliding carton is contact: side_tolerance 0.001 covers the 1.28 mrad tilt.
# Gripper: wide_parallel, jaws opening 0.12 m (small_parallel's 0.09 m is narrower than the
# carton both ways: every sample would be blocked by the carton itself). "-z" (priority 3) is
# accessible at every sample and the centre one (index 2 of 5, the middle of the top at z =
# 0.255) is chosen. "+y" (the gripper comes from the sensor's side) is retrievable but no
# sample is free: the palm (to x = +-0.08) and the fingers (outer faces at x = +-0.07) travel
# in past the bleach bottle, whose points start at x = 0.075 and whose 8 and 16 mm cells reach
# x = 0.072 and 0.064. "-x" and "-y" are accessible too.
name: real_milk_carton
workspace:
  min: [-0.32, -0.30, -0.02]
  max: [ 0.20,  0.20,  0.30]
analysis: {resolution: 0.0005, side_tolerance: 0.001}
gripper: grippers/wide_parallel.yaml
target: carton
objects:
  - id: carton
    model: objects/real_milk_carton.yaml
    pose: {position: [0, 0, 0.1275]}
capture:
  cloud: real/clouds/milk_cartoon_all_small_clorox.pcd
  pose: {position: [-0.419202, -0.617119, 0.463277], orientation: {xyzw: [-0.836376081, 0.291451234, -0.156263480, 0.437164677]}}
  planes: {max: 1, distance: 0.008, min_points: 20000}
  object_margin: 0.016
octree:
  resolution: 0.004
  levels:
    - {within: 0.10, cell: 0.004}
    - {within: 0.25, cell: 0.008}
    - {cell: 0.016}
expect:
  accessible: true
  direction: "-z"
  sample_index: 2
  retrievable: {"-z": true, "+x": false, "-x": true, "+y": true, "-y": true}
  direction_accessible: {"-z": true, "+x": false, "-x": true, "+y": false, "-y": true}
