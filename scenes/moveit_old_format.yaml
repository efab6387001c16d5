format: visaccess/scene-1
# A MoveIt scene in the older text format (moveit/clutter_old_format.scene: no object pose
# line, no subframes; MoveIt tells it by the line after the first '* ID', a shape count with no
# space in it), whose frame stands 5 cm along -x of the world: the obstacle's `pose` moves it
# by +0.05 in x, so the table (its box at x -0.05 in the file) lies centred under the box.
# Every shape type but the cylinder: a book (box) 4 cm from the box's +x face, a roof (an
# inline mesh, a triangular prism 24 x 12 cm, 5 cm high, its underside at z 0.40) over the box,
# and a sphere and a cone (one object, obstacles clutter/0 and clutter/1) standing 11.5 cm or
# more from the box's sides and from the gripper's palm.
# Pins: +x (the gripper coming in along +x to the box's -x face, the box pulled out along -x)
# is the only free direction, the gripper fitting at every sample (the centre one, 4 of 9,
# chosen); -x pushes the box into the book; +y (down) into the table; -y (up) into the roof.
# Counts at 0.5 mm, by hand: along x the box's 7 x 30 cm back face (140 x 600 pixels) lies
# wholly behind the book; along z its 19 x 7 cm bottom or top (380 x 140) wholly behind the
# table or the roof (24 x 12 cm, covering it).
name: moveit_old_format
workspace:
  min: [-0.30, -0.30, -0.02]
  max: [ 0.30,  0.30,  0.58]
analysis:
  resolution: 0.0005
  contact_tolerance: 0.0005
gripper: grippers/small_parallel.yaml
target: cereal_box
objects:
  - id: cereal_box
    model: objects/cereal_box.yaml
    pose: {position: [0, 0, 0.15], orientation: {rpy: [1.5707963267948966, 0, 0]}}
obstacles:
  - moveit_scene: moveit/clutter_old_format.scene
    pose: {position: [0.05, 0, 0]}
expect:
  accessible: true
  direction: "+x"
  sample_index: 4
  retrievable: {"-x": false, "+x": true, "+y": false, "-y": false}
  occluded_samples: {"-x": 84000, "+x": 0, "+y": 53200, "-y": 53200}
