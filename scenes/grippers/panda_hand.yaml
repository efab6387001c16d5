format: visaccess/gripper-1
# The Franka Emika Panda hand, from MoveIt's own robot description (moveit_resources'
# panda_description, copied unchanged into ../robots/: see its README.md): the links
# panda_hand, panda_leftfinger and panda_rightfinger with their collision meshes, the
# fingers open to the joint's upper limit (panda_finger_joint2 mimics panda_finger_joint1).
#
# The gripper frame, derived from the URDF and its meshes (README, "Grippers from URDF"):
#   approach  the hand's z: the fingers point along it (both finger joints sit at z 0.0584).
#   closing   the hand's y: the fingers slide along it (joint axes 0 1 0 and 0 -1 0), so the
#             gripper's x is the hand's y and its y the hand's -x.
#   origin    on the hand's axis (x = y = 0) at the palm's inner face: hand.stl's ridge
#             between the finger slots, the collision hand's highest point there, is at
#             z 0.06596 m; 0.066, so the palm rests on the contact point, not in it. (The
#             joints' origin, 0.0584, lies 7.6 mm inside the collision palm: a frame there
#             would put the palm 7.6 mm into every object it grasps.)
#   finger_length  the finger tips (finger.stl's top, 0.05385 m above the joint origin:
#             z 0.11225) less the origin: 0.0462 m. The pads, the fingers' inner faces at
#             y = +-0.04, run from z 0.0946 to 0.1122; their middle, 0.1034, is MoveIt's tool
#             centre (panda_hand_tcp), 0.0374 m beyond this origin.
id: panda_hand
urdf:
  file: ../robots/panda_description/urdf/panda.urdf
  packages: {moveit_resources_panda_description: ../robots/panda_description}
  root: panda_hand
  joints: {panda_finger_joint1: 0.04}
  geometry: collision
  frame:
    origin: [0, 0, 0.066]
    approach: [0, 0, 1]
    closing: [0, 1, 0]
  finger_length: 0.0462
