format: visaccess/scene-1
# Relative paths: the gripper, the objects and the obstacle mesh are named relative to this
# file's folder; the objects name their meshes relative to theirs. Breaks nothing.
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper: ../grippers/mesh_cube.yaml
target: from_obj
objects:
  - id: from_obj
    model: ../objects/cube_obj.yaml
  - id: from_stl
    model: ../objects/cube_stl.yaml
    pose: {position: [0.2, 0, 0]}
obstacles:
  - mesh: ../objects/open_cube.obj   # an obstacle need not be closed
    pose: {position: [-0.2, 0, 0]}
