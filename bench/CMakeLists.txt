# The timing report (paper Table I): GL and ray-cast oracles side by side, in one run.
add_executable(visaccess-bench bench_main.cpp)
target_link_libraries(visaccess-bench PRIVATE visaccess_engine visaccess_gl visaccess_raycast visaccess_warnings)
set_target_properties(visaccess-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
