format: visaccess/gripper-1
# The paper's small parallel-jaw gripper (Figs. 3, 6, 7): fingers 6 cm long, 9 cm apart.
id: small_parallel
parallel_jaw:
  opening: 0.09
  finger: {length: 0.06, width: 0.02, thickness: 0.01}
  palm: {size: [0.13, 0.04, 0.03]}
