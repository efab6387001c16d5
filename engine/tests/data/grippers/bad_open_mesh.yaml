format: visaccess/gripper-1
# Breaks: a mesh gripper whose mesh is not closed.
id: open_gripper
mesh:
  path: ../objects/open_cube.obj   # <- line 5: the error
  finger_length: 0.05
