# visaccess_bench(NAME SOURCE... [LINK target...]): a bench program in bin/, on the engine,
# both oracles and CLI11 (every bench reads its options through bench/bench_options.hpp),
# knowing the source folder (VISACCESS_SOURCE_DIR) for the bundled scenes.
function(visaccess_bench name)
  cmake_parse_arguments(B "" "" "LINK" ${ARGN})
  add_executable(${name} ${B_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE visaccess_engine visaccess_gl visaccess_raycast CLI11::CLI11
                        visaccess_warnings ${B_LINK})
  target_compile_definitions(${name} PRIVATE VISACCESS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endfunction()

# What the benches share: generated scenes (world, report), the floor, plots, writers.
add_library(visaccess_bench_common STATIC bench_scenes.cpp floor.cpp svg_plot.cpp machine_info.cpp report_writers.cpp
            report_maps.cpp)
target_link_libraries(visaccess_bench_common PUBLIC visaccess_engine PRIVATE visaccess_warnings)

# The report's plots and writers (label unit): built in every preset, the bench programs below not.
add_executable(test_report test_report.cpp)
target_link_libraries(test_report PRIVATE visaccess_bench_common visaccess_warnings)
target_include_directories(test_report PRIVATE ${PROJECT_SOURCE_DIR}/engine/tests)  # check.hpp
visaccess_check_cases(test_report PREFIX unit.test_report LABELS unit)

# The bench programs and their bench.* tests (VISACCESS_BENCHES, off in the sanitize preset,
# whose stages run no bench).
if(NOT VISACCESS_BENCHES)
  return()
endif()

# The timing report (paper Table I): GL and ray-cast oracles side by side, in one run.
visaccess_bench(visaccess-bench bench_main.cpp)

# The bench runs and its two oracles agree on every bundled scene (no timing is asserted).
file(GLOB bench_scenes CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/*.yaml)
add_test(NAME bench.runs_and_oracles_agree COMMAND visaccess-bench --repeat 1 ${bench_scenes})
set_tests_properties(bench.runs_and_oracles_agree PROPERTIES LABELS bench)

# The world model from range data (clouds, octree, planes, cells in and out of the sweeps).
visaccess_bench(visaccess-bench-world world_bench.cpp LINK visaccess_bench_common ${VISACCESS_LZF_LIBRARY})
target_include_directories(visaccess-bench-world SYSTEM PRIVATE ${VISACCESS_LZF_INCLUDE_DIR})
target_include_directories(visaccess-bench-world PRIVATE ${PROJECT_SOURCE_DIR}/engine/tests)  # pcd_binary_twin.hpp
add_test(NAME bench.world_runs COMMAND visaccess-bench-world --quick --repeat 1)
set_tests_properties(bench.world_runs PROPERTIES LABELS bench TIMEOUT 300)

# Paper VII-C (far vs near, top-first vs centre) and Table I's quality row, on both oracles.
visaccess_bench(visaccess-bench-modes modes_bench.cpp)
# A quick run on a few fixtures: it runs, and its oracles agree on every variant.
add_test(NAME bench.modes_runs COMMAND visaccess-bench-modes --repeat 1
         ${PROJECT_SOURCE_DIR}/scenes/far_mode.yaml ${PROJECT_SOURCE_DIR}/scenes/contact_order_top.yaml
         ${PROJECT_SOURCE_DIR}/scenes/quality_fig9.yaml --quality ${PROJECT_SOURCE_DIR}/scenes/quality_collar.yaml)
set_tests_properties(bench.modes_runs PROPERTIES LABELS bench TIMEOUT 300)

# Fast counts against full counts (analysis.counts), both oracles; a quick run checks that
# their verdicts agree on a few fixtures (every fixture: the fast.* tests in scenes/).
visaccess_bench(visaccess-bench-counts counts_bench.cpp)
add_test(NAME bench.counts_runs COMMAND visaccess-bench-counts --repeat 1
         ${PROJECT_SOURCE_DIR}/scenes/paper_cereal_box.yaml ${PROJECT_SOURCE_DIR}/scenes/quality_fig9.yaml
         ${PROJECT_SOURCE_DIR}/scenes/thin_rod_subpixel_conservative.yaml)
set_tests_properties(bench.counts_runs PROPERTIES LABELS bench TIMEOUT 300)

# visaccess-report: the paper's Table I (Markdown, CSV, JSON), sweeps with SVG plots, overviews.
visaccess_bench(visaccess-report report_main.cpp report_sweeps.cpp fcl_peer.cpp fcl_methods.cpp LINK visaccess_bench_common visaccess_exact fcl octomap octomath)

# The whole report once, quickly (label bench).
add_test(NAME bench.report_quick COMMAND ${CMAKE_COMMAND}
  "-DCOMMAND=$<TARGET_FILE:visaccess-report>|--quick|--repeat|1|--out|${PROJECT_BINARY_DIR}/bench-report"
  -DRC=0 "-DSTDOUT=Accessibility test without quality measuring: GL/OSMesa [0-9]"
  -DCLEAN=${PROJECT_BINARY_DIR}/bench-report "-DGLOB=${PROJECT_BINARY_DIR}/bench-report/plots/*.svg" -DGLOB_COUNT=5
  -P ${PROJECT_SOURCE_DIR}/engine/tests/cli/run_cli.cmake)
set_tests_properties(bench.report_quick PROPERTIES LABELS bench TIMEOUT 600)

# The thin-obstacle stress set (issue 10): generated scenes, both oracles and modes against
# the exact geometry. ctest runs the quick subset: conservative mode must accept nothing
# the exact geometry blocks, and keep its resting contacts free.
visaccess_bench(visaccess-bench-map map_bench.cpp LINK visaccess_exact)
add_test(NAME bench.map_runs COMMAND visaccess-bench-map --repeat 1 --directions 24)
set_tests_properties(bench.map_runs PROPERTIES LABELS bench TIMEOUT 300)

visaccess_bench(visaccess-stress-thin thin_stress.cpp fcl_methods.cpp fcl_peer.cpp LINK visaccess_exact fcl octomap octomath)
target_compile_definitions(visaccess-stress-thin PRIVATE VISACCESS_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_test(NAME bench.thin_stress_quick COMMAND visaccess-stress-thin --quick --out ${PROJECT_BINARY_DIR}/stress-thin-quick)
set_tests_properties(bench.thin_stress_quick PROPERTIES LABELS "bench;exact")

# What the conservative mode costs against the plain one, both oracles (reported, not asserted).
visaccess_bench(visaccess-bench-conservative conservative_cost.cpp)
add_test(NAME bench.conservative_runs COMMAND visaccess-bench-conservative --repeat 1 ${PROJECT_SOURCE_DIR}/scenes/thin_rod_subpixel.yaml)
set_tests_properties(bench.conservative_runs PROPERTIES LABELS bench)

# What geometry outside every sweep costs, both oracles, meshes of 100k and 1M triangles (issue 7).
visaccess_bench(visaccess-bench-speed speed_bench.cpp)
add_test(NAME bench.speed_runs COMMAND visaccess-bench-speed --quick --repeat 1)
set_tests_properties(bench.speed_runs PROPERTIES LABELS bench TIMEOUT 300)

# The least program for the analysis' GL work (libOSMesa linked), against which a whole
# visaccess process is timed (bench/speed_process); its counts are the analysis' own.
if(VISACCESS_WITH_OSMESA)
  add_executable(visaccess-bench-minimal-osmesa minimal_osmesa.cpp)
  target_link_libraries(visaccess-bench-minimal-osmesa PRIVATE visaccess_engine visaccess_glad PkgConfig::OSMESA visaccess_warnings)
  set_target_properties(visaccess-bench-minimal-osmesa PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endif()

# The mutation check of the fixtures (issue 27): every element moved by 1 and 5 pixels and
# turned by a degree, judged by expect and the golden. ctest runs it on two fixtures; by hand
# `visaccess-mutate` runs all of them (README, Tests).
visaccess_bench(visaccess-mutate mutate_fixtures.cpp)
target_compile_definitions(visaccess-mutate PRIVATE VISACCESS_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_test(NAME bench.mutate_sample COMMAND visaccess-mutate paper_cereal_box gripper_blocked_center
         --out ${PROJECT_BINARY_DIR}/mutate-sample)
set_tests_properties(bench.mutate_sample PROPERTIES LABELS bench TIMEOUT 300)

# FCL as its users call it (bench/fcl_methods): each method's verdicts on tiny sweeps whose
# answers are known, what FCL 0.7 really does pinned (label exact).
add_executable(test_fcl_methods test_fcl_methods.cpp fcl_methods.cpp)
target_link_libraries(test_fcl_methods PRIVATE visaccess_exact visaccess_engine fcl octomap octomath visaccess_warnings)
target_compile_definitions(test_fcl_methods PRIVATE VISACCESS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(test_fcl_methods PRIVATE ${PROJECT_SOURCE_DIR}/engine/tests)  # check.hpp
visaccess_check_cases(test_fcl_methods PREFIX bench.test_fcl_methods LABELS "bench;exact")
