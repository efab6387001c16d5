format: visaccess/scene-1
# Issue 11 defect 7: `compare` without --images wrote into visaccess-compare/<name>, and
# this name climbed two folders up. It disagrees on purpose (the scene of
# engine/tests/data/scenes/edges_on_pixel_centres.yaml), so compare writes a picture.
name: ../../escaped
workspace: {min: [0, 0, 0], max: [0.125, 0.125, 0.125]}
analysis: {resolution: 0.0009765625}
gripper: ../../data/grippers/mesh_cube.yaml
target: box
objects:
  - id: box
    model: ../../data/objects/edge_box.yaml
    pose: {position: [0.04931640625, 0.048828125, 0.0244140625]}
obstacles:
  - box: {size: [0.1, 0.1, 0.001953125]}
    pose: {position: [0.0625, 0.0625, 0.1]}
