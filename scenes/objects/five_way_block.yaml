format: visaccess/object-1
# A 6 x 6 x 12 cm block graspable from the top and from each side: the target of the
# captured scenes. Each contact is one point at the middle of the face the gripper meets;
# the jaws close across the block's other horizontal axis.
id: five_way_block
shape:
  box: {size: [0.06, 0.06, 0.12]}
accessibility:
  - name: "-z"
    direction: [0, 0, -1]
    priority: 3
    contact_curve: {points: [[0, 0, 0.06]], closing: [0, 1, 0]}
  - name: "-x"
    direction: [-1, 0, 0]
    priority: 2
    contact_curve: {points: [[0.03, 0, 0]], closing: [0, 1, 0]}
  - name: "+x"
    direction: [1, 0, 0]
    priority: 2
    contact_curve: {points: [[-0.03, 0, 0]], closing: [0, 1, 0]}
  - name: "-y"
    direction: [0, -1, 0]
    priority: 2
    contact_curve: {points: [[0, 0.03, 0]], closing: [1, 0, 0]}
  - name: "+y"
    direction: [0, 1, 0]
    priority: 2
    contact_curve: {points: [[0, -0.03, 0]], closing: [1, 0, 0]}
