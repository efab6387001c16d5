format: visaccess/scene-1
# The cereal box standing in a shelf compartment open toward -x, from moveit/shelf.scene (the
# newer format): the shelf is one object of five box shapes (obstacles shelf/0 to shelf/4)
# whose object pose turns it 90 degrees about z (quaternion 0 0 0.7071 0.7071, x y z w as
# MoveIt writes it), so its shapes' poses, given in the shelf's frame, only meet the world once
# composed with it. In the world the compartment is y in [-0.08, 0.08], z in [0, 0.34], its back
# wall's inner face at x = 0.12 and its walls flush with the box's front face (x = -0.095).
# The .scene's copy of the box is excluded; a bottle (cylinder) stands outside, 13.5 cm or more
# from anything the box or the gripper sweeps.
# Pins: +x (the gripper coming in along +x to the front face, the box pulled out along -x) is
# the only free direction: the box's 7 cm fits between the side walls with the fingers (at
# 4.5 to 5.5 cm from its middle plane, inside the walls' 8 cm) at every sample, so the centre
# sample (4 of 9) is chosen; -x pushes the box into the back wall; +y (down) meets the bottom
# board it stands on; -y (up) meets the top board 4 cm above it.
# Counts at 0.5 mm, by hand: along x the box's 7 x 30 cm back face (140 x 600 pixels) lies
# wholly behind the back wall; along z its 19 x 7 cm bottom or top (380 x 140) wholly behind a
# board; out along -x nothing is in front.
name: moveit_shelf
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
  - moveit_scene: moveit/shelf.scene
    exclude: [cereal_box]
expect:
  accessible: true
  direction: "+x"
  sample_index: 4
  retrievable: {"-x": false, "+x": true, "+y": false, "-y": false}
  occluded_samples: {"-x": 84000, "+x": 0, "+y": 53200, "-y": 53200}
