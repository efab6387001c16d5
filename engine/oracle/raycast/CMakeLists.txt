visaccess_layer(raycast oracle/raycast
  SOURCES raycast_oracle.cpp range_sensor.cpp
  PUBLIC visaccess_oracle
  PRIVATE embree TBB::tbb Threads::Threads)
