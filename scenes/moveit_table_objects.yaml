format: visaccess/scene-1
# The paper's Figs. 4 and 5 (paper_cereal_box.yaml) as a MoveIt planning scene would give it:
# every obstacle comes from moveit/table.scene (the newer format: object poses, shape poses
# relative to them, a subframe, colours), and the .scene's own copy of the cereal box is
# excluded (it is the target, a complete model from the object database here).
# The .scene's table is a 60 x 60 x 2 cm box whose top is z = 0 (object pose z -0.01), the
# books are the paper's neighbours (5 x 30 x 40 cm, 4 cm from the box's -x and +x faces), and
# a mug (cylinder r 4 cm, 10 cm long, its shape 5 cm up in the mug's frame at y 0.22), an
# orange (sphere r 4 cm at y -0.22) and a funnel (a cone r 4 cm, 12 cm long, and a spout
# cylinder, two shapes: obstacles funnel/0 and funnel/1, at x = y = 0.22) stand 14 cm or more
# from the box's sides, beyond the neighbours' 15 cm half-length and the gripper's palm (6.5 cm
# either side of the box's middle plane), so they change nothing:
# Pins (as the paper's): -x and +x blocked by the books; +y (from below) by the table top;
# -y (from the top) free, the gripper fitting at every sample, the centre one (4 of 9) chosen.
# Counts at 0.5 mm, by hand: along x the box's back face, 7 x 30 cm (140 x 600 pixels), lies
# wholly behind a book; from below its 19 x 7 cm bottom (380 x 140) wholly behind the table.
name: moveit_table_objects
workspace:
  min: [-0.30, -0.30, -0.02]
  max: [ 0.30,  0.30,  0.58]
analysis:
  resolution: 0.0005
  contact_tolerance: 0.0005
gripper: grippers/small_parallel.yaml
target: cereal_box
objects:
  - id: cereal_box          # 19 x 7 x 30 cm once stood up: local y becomes world z
    model: objects/cereal_box.yaml
    pose: {position: [0, 0, 0.15], orientation: {rpy: [1.5707963267948966, 0, 0]}}
obstacles:
  - moveit_scene: moveit/table.scene
    exclude: [cereal_box]
expect:
  accessible: true
  direction: "-y"
  sample_index: 4
  retrievable: {"-x": false, "+x": false, "+y": false, "-y": true}
  occluded_samples: {"-x": 84000, "+x": 84000, "+y": 53200, "-y": 0}
