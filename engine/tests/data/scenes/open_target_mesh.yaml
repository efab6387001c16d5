format: visaccess/scene-1
# Breaks: its target's object file names an open mesh; the error is in the object file
# (bad_open_mesh.yaml:5), not here. Used by the CLI tests.
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper: ../grippers/mesh_cube.yaml
target: open
objects:
  - id: open
    model: ../objects/bad_open_mesh.yaml
