# The exact-geometry model (FCL 0.7, Debian's libfcl-dev): no pixels, for checking the oracles.
find_package(fcl 0.7 REQUIRED)
add_library(visaccess_exact STATIC exact_sweep.cpp query_judge.cpp)
target_link_libraries(visaccess_exact PUBLIC visaccess_engine PRIVATE fcl visaccess_warnings)
