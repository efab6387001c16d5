# The timing report (paper Table I): GL and ray-cast oracles side by side, in one run.
add_executable(visaccess-bench bench_main.cpp)
target_link_libraries(visaccess-bench PRIVATE visaccess_engine visaccess_gl visaccess_raycast visaccess_warnings)
set_target_properties(visaccess-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# The bench runs and its two oracles agree on every bundled scene (no timing is asserted).
file(GLOB bench_scenes CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/*.yaml)
add_test(NAME bench.runs_and_oracles_agree COMMAND visaccess-bench --repeat 1 ${bench_scenes})
set_tests_properties(bench.runs_and_oracles_agree PROPERTIES LABELS bench)

# The world model from range data (clouds, octree, planes, cells in and out of the sweeps).
add_executable(visaccess-bench-world world_bench.cpp)
target_link_libraries(visaccess-bench-world PRIVATE visaccess_engine visaccess_gl visaccess_raycast visaccess_warnings)
target_compile_definitions(visaccess-bench-world PRIVATE VISACCESS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(visaccess-bench-world PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
add_test(NAME bench.world_runs COMMAND visaccess-bench-world --quick --repeat 1)
set_tests_properties(bench.world_runs PROPERTIES LABELS bench TIMEOUT 300)

# visaccess-report: the paper's Table I (Markdown, CSV, JSON), sweeps with SVG plots, overviews.
# world_bench shares the generated scenes.
add_library(visaccess_bench_common STATIC bench_scenes.cpp floor.cpp svg_plot.cpp machine_info.cpp report_writers.cpp)
target_link_libraries(visaccess_bench_common PUBLIC visaccess_engine PRIVATE visaccess_warnings)
target_link_libraries(visaccess-bench-world PRIVATE visaccess_bench_common)
if(TARGET visaccess_exact)
  add_executable(visaccess-report report_main.cpp fcl_peer.cpp)
  target_link_libraries(visaccess-report PRIVATE visaccess_bench_common visaccess_exact visaccess_gl visaccess_raycast visaccess_warnings)
  target_compile_definitions(visaccess-report PRIVATE VISACCESS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(visaccess-report PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endif()
