format: visaccess/scene-1
# Names objects/bad_point_samples.yaml, whose one-point contact curve asks for 3 samples.
workspace: {min: [-0.2, -0.2, -0.2], max: [0.2, 0.2, 0.2]}
gripper: ../../../../scenes/grippers/small_parallel.yaml
target: box
objects:
  - id: box
    model: ../objects/bad_point_samples.yaml
