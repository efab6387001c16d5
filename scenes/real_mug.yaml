format: visaccess/scene-1
# Pins: a real stereo capture (PCL's test/table_scene_mug_stereo_textured.pcd, BSD-3-Clause,
# PointCloudLibrary/pcl @1fdb03883eab): a mug on a table. The target is a cylinder; its handle,
# which the model leaves out, stays in the point cloud and is the obstacle: the mug cannot be
# pulled out toward the handle. Every number below is printed by scripts/fit-real-fixtures (mug).
#
# Frame. The cloud is in the camera's optical frame (640 x 480, fx = fy = 964.4, 209,280 finite
# points); its VIEWPOINT (a half turn about x) is metadata and moves nothing. The table: RANSAC
# (5 mm) then least squares to a fixed point, n = (0.016185, -0.837627, -0.546003), d = -0.528867
# (123,126 inliers, rms 0.87 mm): world z is n, the sensor 0.529 m above the table. The mug's
# axis: a circle fitted to the points' xy, the outer front arc (7,087 points over 150 deg of
# azimuth, the side facing the sensor) jointly with the inner back arc (3,206 points: the inside
# of the far wall, seen over the rim), concentric: outer radius 0.0413, inner 0.0358 (a 5.5 mm
# wall), rms 1.0 / 0.7 mm. 1-cm bands give the axis within 1.2 deg of the table normal
# (upright). Height 0.100: the 99th percentile of the wall's points (the rim; the median of the
# 30-degree sectors' 99th percentiles is 0.097). World origin on the table under the axis, x
# toward the handle (azimuth of its points' centroid), y = z cross x. The sensor is at (0.04,
# -0.61, 0.53), 0.61 m away, 38 deg above the horizontal: it sees the -y half.
#
# Capture. visaccess's RANSAC finds the table (123,125 inliers, 0.06 mrad off world z, within
# 0.02 mm of z = 0 here) and the far wall (39,090 inliers, 1.3 m behind, below the table's
# level, outside the workspace). object_margin 0.012 is the least (to the mm) that takes every
# point of the mug's body: stereo outliers at the rim's left end (next to the occlusion band)
# reach 11.1 mm from the model (10.6 mm above its top); at 0.010 they stay and block "-z".
# 14,520 points are the mug's (object_points; 14,073 at margin 0.006); 32,545 go into the
# octree, the handle's 1,690 among them (x 0.053..0.085, |y| < 0.013, z 0.016..0.088: the part
# more than 12 mm from the body). A blob of 238 points floating at z 0.12-0.14 off the rim's
# left end (the same artefact) is 5.8 cm from the axis, above the mug: it blocks nothing.
# - "-z" (priority 3): the mug leaves upward: free (95 % of that space seen free). The jaws close
#   along y, 3.7 mm clear of the mug each side, away from the handle: accessible, chosen.
# - "+x": the mug slides toward -x: nothing there (86 % seen free): free, and all 3 samples fit.
# - "-x": the mug slides toward +x into its own handle (164 cells): not retrievable.
# - "+y", "-y": free (toward the sensor, 73 % seen free; away from it, 57 % seen, 35 % hidden
#   behind the mug). Their jaws close along x, so the +x finger travels past the handle's roots:
#   the samples at z = 0.03 and 0.07 meet them, the middle one (z = 0.05) passes the handle's
#   hole. That depends on how much of the roots the margin takes (at 0.015 all three samples are
#   free), so their accessibility is not pinned.
# The table under the sliding mug is contact (side_tolerance 0.001).
name: real_mug
workspace:
  min: [-0.20, -0.20, -0.02]
  max: [ 0.25,  0.25,  0.25]
analysis: {resolution: 0.0005, side_tolerance: 0.001}
gripper: grippers/small_parallel.yaml
target: mug
objects:
  - id: mug
    model: objects/real_mug.yaml
    pose: {position: [0, 0, 0.05]}
capture:
  cloud: real/clouds/table_scene_mug_stereo_textured.pcd
  pose: {position: [0.036982, -0.609764, 0.528867], orientation: {xyzw: [-0.875959689, -0.075471009, 0.031719946, 0.475386784]}}
  planes: {max: 2, distance: 0.005, min_points: 20000}
  object_margin: 0.012
octree:
  resolution: 0.004
  levels:
    - {within: 0.10, cell: 0.004}
    - {within: 0.25, cell: 0.008}
    - {cell: 0.016}
expect:
  accessible: true
  direction: "-z"
  sample_index: 0
  retrievable: {"-z": true, "+x": true, "-x": false, "+y": true, "-y": true}
  direction_accessible: {"-z": true, "+x": true, "-x": false}
