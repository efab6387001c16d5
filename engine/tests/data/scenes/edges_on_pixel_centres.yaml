format: visaccess/scene-1
# Breaks agreement on purpose (for the test of `visaccess compare`): the target's left
# and right silhouette edges lie exactly on pixel centres (x = 40.5 and 60.5 pixels), in
# coordinates exact in binary. GL's top-left fill rule takes the left column and drops the
# right one (20 columns); a ray through an edge hits it (21 columns). A plate above
# occludes everything: 600 against 630 samples, beyond the agreement tolerance.
workspace: {min: [0, 0, 0], max: [0.125, 0.125, 0.125]}
analysis: {resolution: 0.0009765625}
gripper: ../grippers/mesh_cube.yaml
target: box
objects:
  - id: box
    model: ../objects/edge_box.yaml
    pose: {position: [0.04931640625, 0.048828125, 0.0244140625]}
obstacles:
  - box: {size: [0.1, 0.1, 0.001953125]}
    pose: {position: [0.0625, 0.0625, 0.1]}
