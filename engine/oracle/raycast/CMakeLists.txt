# Embree is opened at run time (embree_api.hpp): only its header is used here.
visaccess_layer(raycast oracle/raycast
  SOURCES embree_api.cpp raycast_oracle.cpp raycast_embree.cpp raycast_scenes.cpp raycast_queries.cpp
          raycast_conservative.cpp range_sensor.cpp
  PUBLIC visaccess_oracle
  PRIVATE TBB::tbb Threads::Threads)
target_include_directories(visaccess_raycast SYSTEM PRIVATE $<TARGET_PROPERTY:embree,INTERFACE_INCLUDE_DIRECTORIES>)
