format: visaccess/gripper-1
# A valid mesh gripper: the closed STL cube, named relative to this file's folder.
id: cube_gripper
mesh: {path: ../objects/cube.stl, finger_length: 0.05}
