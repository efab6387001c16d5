format: visaccess/scene-1
# Breaks: analysis.priorities names an access the target has not ("top"; box.yaml has
# only "-x"). The error is at that key: line 9, column 15.
workspace: {min: [-0.2, -0.2, -0.2], max: [0.2, 0.2, 0.2]}
analysis:
  resolution: 0.002
  priorities:
    "-x": 2
    top: 1       # <- line 9
gripper: ../../../../scenes/grippers/small_parallel.yaml
target: box
objects:
  - id: box
    model: ../objects/box.yaml
