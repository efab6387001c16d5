format: visaccess/gripper-1
# The Panda hand (panda_hand.yaml) as a parallel-jaw box model of the same opening: each part
# the bounding box of the URDF's, in the same gripper frame, rounded out to the 0.5 mm grid.
#   opening  0.08 m: the pads' inner faces at the joint's 0.04, +-0.04 m along the closing axis.
#   finger   length 0.0462 (origin to tips, as panda_hand.yaml), width 0.021 (finger.stl's x,
#            0.02097), thickness 0.0265 (its y, 0.02640: pad to the base's outer face).
#   palm     hand.stl's bounds: 0.208 along the closing axis (its y, -0.10399 to 0.10043,
#            centred), 0.0635 across (its x, +-0.03164) and 0.092 deep (z -0.0259 to the origin, 0.066).
# The real fingers are narrower toward their tips (the pads' outer faces slope in to 0.014 m)
# and recessed on their inner faces near the palm: panda_fingers_past_ledges decides by that.
id: panda_box
parallel_jaw:
  opening: 0.08
  finger: {length: 0.0462, width: 0.021, thickness: 0.0265}
  palm: {size: [0.208, 0.0635, 0.092]}
