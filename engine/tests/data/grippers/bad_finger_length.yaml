format: visaccess/gripper-1
# Breaks: a finger length that is not above zero.
id: small
parallel_jaw:
  opening: 0.05
  finger: {length: 0, width: 0.01, thickness: 0.01}   # <- line 6, column 12 (`length`): the error
  palm: {size: [0.06, 0.02, 0.02]}
