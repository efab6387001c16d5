# The exact-geometry model (FCL 0.7, Debian's libfcl-dev): no pixels, for checking the oracles.
# A checking tool of this project, not installed with the engine.
find_package(fcl 0.7 REQUIRED)
visaccess_layer(exact exact
  SOURCES exact_sweep.cpp query_judge.cpp
  PUBLIC visaccess_analysis
  PRIVATE fcl
  NOT_INSTALLED)
