format: visaccess/scene-1
# Pins: a non-convex target is tested by its own back faces. A post stands in the notch
# of a U-shaped block: it blocks the directions in which pulling the block out drags a
# part of the U through the post, and leaves free those in which the post slides out of
# the notch's opening (or the block lifts off it), where a test of the convex hull, which
# holds the post, would call every direction blocked.
#
# Geometry (world, metres). U block (meshes/u_block.obj) on a table, z in [0, 0.07]:
# outline x, y in [-0.04, 0.04], notch x in [-0.01, 0.04], |y| <= 0.02, open toward +x.
# Post x in [0, 0.02], |y| <= 0.01, z in [0, 0.10]: 1 cm from the notch's base and walls.
# - "-x" (priority 4; pulled out toward +x): the back face is the base's outer face
#   x = -0.04 (|y| <= 0.04, z <= 0.07); the post is in front of it: not retrievable.
# - "+y" (priority 3; pulled out toward -y): back faces are the outer face y = 0.04 and the
#   lower arm's inner face y = -0.02; the post (y <= 0.01) is in front of the former:
#   not retrievable (the +y arm would be dragged through the post).
# - "+x" (priority 2; pulled out toward -x): back faces are the arm tips x = 0.04
#   (|y| in [0.02, 0.04]) and the notch's base face x = -0.01 (|y| <= 0.02); the post lies
#   behind the base face (x >= 0) and beside the arm tips: retrievable. The gripper comes
#   from -x onto (-0.04, 0, 0.035), jaws along y: fingers at |y| in [0.045, 0.055] (5 mm
#   beyond the arms), tips at x = 0.02; palm face on the base: accessible, chosen.
# - "-z" (priority 1; lifted): the post is over the notch, outside the U's footprint:
#   retrievable.
name: notch_obstacle
workspace:
  min: [-0.15, -0.15, -0.02]
  max: [ 0.15,  0.15,  0.20]
analysis:
  resolution: 0.0005
gripper: grippers/small_parallel.yaml
target: u_block
objects:
  - id: u_block
    model: objects/u_block.yaml
    pose: {position: [0, 0, 0.035]}
planes:
  - id: table
    polygon: [[-0.2, -0.2, 0], [0.2, -0.2, 0], [0.2, 0.2, 0], [-0.2, 0.2, 0]]
obstacles:
  - id: notch_post
    box: {size: [0.02, 0.02, 0.10]}
    pose: {position: [0.01, 0, 0.05]}
expect:
  accessible: true
  direction: "+x"
  sample_index: 0
  retrievable: {"-x": false, "+y": false, "+x": true, "-z": true}
