format: visaccess/gripper-2    # <- line 1: the error (no such version)
# Breaks: the wrong format string.
id: small
parallel_jaw:
  opening: 0.05
  finger: {length: 0.04, width: 0.01, thickness: 0.01}
  palm: {size: [0.06, 0.02, 0.02]}
