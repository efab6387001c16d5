format: visaccess/scene-1
# Issue 11 defect 5: a gripper opening of 1e308 m (line 8) made the gripper's fingers
# overflow to infinity.
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper:
  id: huge
  parallel_jaw:
    opening: 1e308
    finger: {length: 0.04, width: 0.01, thickness: 0.01}
    palm: {size: [0.06, 0.02, 0.02]}
target: box
objects:
  - id: box
    model: ../../data/objects/box.yaml
