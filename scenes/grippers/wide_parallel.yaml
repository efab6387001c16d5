format: visaccess/gripper-1
# small_parallel with jaws that open 0.12 m (palm 0.16 m): for objects 9 to 11 cm wide, such
# as the half-gallon milk carton of real_milk_carton (0.0959 x 0.0991 m).
id: wide_parallel
parallel_jaw:
  opening: 0.12
  finger: {length: 0.06, width: 0.02, thickness: 0.01}
  palm: {size: [0.16, 0.04, 0.03]}
