add_library(visaccess_raycast STATIC raycast_oracle.cpp range_sensor.cpp)
target_link_libraries(visaccess_raycast
  PUBLIC visaccess_engine
  PRIVATE embree TBB::tbb Threads::Threads visaccess_warnings)
