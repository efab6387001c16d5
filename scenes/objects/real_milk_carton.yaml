format: visaccess/object-1
# The milk carton of PCL's milk_cartoon_all_small_clorox.pcd, as a box fitted to its points
# (scripts/fit-real-fixtures): a gable-top carton, footprint 9.91 x 9.59 cm, 25.5 cm to the top of its
# (opened) gable. That is a US half-gallon carton (nominal 9.5 x 9.5 x ~24.5 cm), not a 1-litre
# one. The box encloses the gable: the top face is at the highest carton point. Object frame:
# centred, x along the 9.91 cm edge, z up; the gable's ridge runs along x at y = +0.5 cm.
#
# Five accesses. "-z" comes down onto the top, its curve along the ridge, the jaws closing
# across it (y); the side accesses meet the middle of a face, a vertical curve, the jaws closing
# across the carton's other horizontal dimension. The carton is wider than the 0.09 m opening
# of small_parallel in both horizontal dimensions (0.0959 and 0.0991 m): no sample of this box
# can be grasped by it (the fingers overlap the box by 2.9 or 4.6 mm each side), whatever the
# scene. A gripper that opens wider than about 0.10 m grasps it.
id: real_milk_carton
shape:
  box: {size: [0.0991, 0.0959, 0.255]}
accessibility:
  - name: "-z"
    direction: [0, 0, -1]
    priority: 3
    contact_curve:
      points: [[-0.03, 0, 0.1275], [0.03, 0, 0.1275]]
      closing: [0, 1, 0]
      samples: 5
  - name: "+x"
    direction: [1, 0, 0]
    priority: 2
    contact_curve:
      points: [[-0.04955, 0, -0.06], [-0.04955, 0, 0.06]]
      closing: [0, 1, 0]
      samples: 5
  - name: "-x"
    direction: [-1, 0, 0]
    priority: 2
    contact_curve:
      points: [[0.04955, 0, -0.06], [0.04955, 0, 0.06]]
      closing: [0, 1, 0]
      samples: 5
  - name: "+y"
    direction: [0, 1, 0]
    priority: 1
    contact_curve:
      points: [[0, -0.04795, -0.06], [0, -0.04795, 0.06]]
      closing: [1, 0, 0]
      samples: 5
  - name: "-y"
    direction: [0, -1, 0]
    priority: 1
    contact_curve:
      points: [[0, 0.04795, -0.06], [0, 0.04795, 0.06]]
      closing: [1, 0, 0]
      samples: 5
