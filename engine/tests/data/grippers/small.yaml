format: visaccess/gripper-1
# A valid small parallel-jaw gripper. Breaks nothing.
id: small
parallel_jaw:
  opening: 0.05
  finger: {length: 0.04, width: 0.01, thickness: 0.01}
  palm: {size: [0.06, 0.02, 0.02]}
