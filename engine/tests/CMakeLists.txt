# Unit tests: plain executables built on check.hpp, one ctest entry per case
# (unit.EXECUTABLE.CASE, label `unit`; cmake/CheckCases.cmake).
function(visaccess_unit_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE visaccess_engine visaccess_warnings ${ARGN})
  visaccess_check_cases(${name} PREFIX unit.${name} LABELS unit
    ENVIRONMENT "VISACCESS_TEST_DATA=${CMAKE_CURRENT_SOURCE_DIR}/data")
endfunction()

visaccess_unit_test(test_geometry)
visaccess_unit_test(test_side_erosion visaccess_gl visaccess_raycast)
visaccess_unit_test(test_timers)
visaccess_unit_test(test_pictures)
visaccess_unit_test(test_scene_picture visaccess_gl visaccess_raycast)
visaccess_unit_test(test_raycast visaccess_raycast)
visaccess_unit_test(test_loading)
visaccess_unit_test(test_loading_good_input)
visaccess_unit_test(test_compare)
visaccess_unit_test(test_analysis)
visaccess_unit_test(test_quality)
visaccess_unit_test(test_octree)
visaccess_unit_test(test_capture)
visaccess_unit_test(test_real_data)
visaccess_unit_test(test_expectation)
visaccess_unit_test(test_range_sensor visaccess_raycast)
visaccess_unit_test(test_world_loading)
visaccess_unit_test(test_exact visaccess_exact)
visaccess_unit_test(test_work_bound)
visaccess_unit_test(test_result_json)
visaccess_unit_test(test_moveit_scene visaccess_raycast)
visaccess_unit_test(test_urdf_gripper visaccess_raycast)
visaccess_unit_test(test_grasp_output visaccess_raycast)

# The point clouds: good files of every format, bad files, the writers, PCD binary_compressed.
# The writers' and binary_compressed cases compress their own PCDs with liblzf (lzf_compress,
# as PCL's writer); the case of PCL's scene clouds skips (77) where scenes/real/clouds/ does
# not hold them yet.
visaccess_unit_test(test_cloud_reading)
visaccess_unit_test(test_cloud_errors)
visaccess_unit_test(test_cloud_writing ${VISACCESS_LZF_LIBRARY})
target_include_directories(test_cloud_writing SYSTEM PRIVATE ${VISACCESS_LZF_INCLUDE_DIR})
add_executable(test_pcd_compressed test_pcd_compressed.cpp)
target_include_directories(test_pcd_compressed SYSTEM PRIVATE ${VISACCESS_LZF_INCLUDE_DIR})
target_link_libraries(test_pcd_compressed PRIVATE visaccess_engine visaccess_warnings ${VISACCESS_LZF_LIBRARY})
target_compile_definitions(test_pcd_compressed PRIVATE VISACCESS_SCENES="${PROJECT_SOURCE_DIR}/scenes")
visaccess_check_cases(test_pcd_compressed PREFIX unit.test_pcd_compressed LABELS unit SKIP_RETURN_CODE 77
  ENVIRONMENT "VISACCESS_TEST_DATA=${CMAKE_CURRENT_SOURCE_DIR}/data")

# Every oracle on one table of hand-counted cases. Each case is its own process (GL entry
# points are global: OSMesa and EGL never share one); a case runs the whole table on its
# oracle, so that a GL context is made once per oracle, not once per row. A missing GL
# context skips (check.hpp's SKIP), with its reason in the output.
add_executable(test_oracles test_oracles.cpp)
target_link_libraries(test_oracles PRIVATE visaccess_engine visaccess_gl visaccess_raycast visaccess_warnings)
visaccess_check_cases(test_oracles PREFIX unit.test_oracles LABELS unit SKIP_RETURN_CODE 77)
add_subdirectory(cli)
add_subdirectory(reliability)

# Without an EGL context the EGL cases skip with the reason (exit 77, ctest's SKIP_RETURN_CODE).
cli_test(missing_gl_context_skips_the_oracle_cases RC 77
  COMMAND $<TARGET_FILE:test_oracles> gl_egl
  ENV "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent/egl_vendor.json"
  STDOUT "\\[skip\\] gl_egl_matches_hand_counts: no egl context: ")

# Fast counts (analysis.counts: fast): coarse grids, and full against fast on both oracles.
add_executable(test_fast_counts test_fast_counts.cpp)
target_link_libraries(test_fast_counts PRIVATE visaccess_engine visaccess_gl visaccess_raycast visaccess_warnings)
visaccess_check_cases(test_fast_counts PREFIX unit.test_fast_counts LABELS unit SKIP_RETURN_CODE 77)
target_compile_definitions(test_fast_counts PRIVATE VISACCESS_SCENES="${PROJECT_SOURCE_DIR}/scenes")

# Batches against the same queries one by one: the ray caster and OSMesa (skipped without it).
add_executable(test_batch_queries test_batch_queries.cpp)
target_link_libraries(test_batch_queries PRIVATE visaccess_engine visaccess_gl visaccess_raycast visaccess_warnings)
visaccess_check_cases(test_batch_queries PREFIX unit.test_batch_queries LABELS unit SKIP_RETURN_CODE 77)

# The environment's chunks and the views' depth limit (GL cases on OSMesa, where it runs).
visaccess_unit_test(test_environment_chunks visaccess_gl visaccess_raycast)

# Start-up: GL programs kept between processes, and the heap on huge pages.
add_executable(test_start_up test_start_up.cpp)
target_link_libraries(test_start_up PRIVATE visaccess_engine visaccess_gl visaccess_warnings)
visaccess_check_cases(test_start_up PREFIX unit.test_start_up LABELS unit SKIP_RETURN_CODE 77)
target_compile_definitions(test_start_up PRIVATE VISACCESS_SCENES="${PROJECT_SOURCE_DIR}/scenes")

# The free-space proof of fast counts: what it proves free, both oracles count 0.
add_executable(test_query_proof test_query_proof.cpp)
target_link_libraries(test_query_proof PRIVATE visaccess_engine visaccess_gl visaccess_raycast visaccess_warnings)
visaccess_check_cases(test_query_proof PREFIX unit.test_query_proof LABELS unit)
target_compile_definitions(test_query_proof PRIVATE VISACCESS_SCENES="${PROJECT_SOURCE_DIR}/scenes")

# Accessibility maps: the lattice, erosion along any direction, the closed-form fixtures
# (scenes/map_box_*.yaml) on both oracles, fast counts, the picture.
add_executable(test_access_map test_access_map.cpp)
target_link_libraries(test_access_map PRIVATE visaccess_engine visaccess_gl visaccess_raycast visaccess_warnings)
target_compile_definitions(test_access_map PRIVATE VISACCESS_SCENES="${PROJECT_SOURCE_DIR}/scenes")
visaccess_check_cases(test_access_map PREFIX unit.test_access_map LABELS unit SKIP_RETURN_CODE 77)

# GL against the ray caster over a fixture's whole map (scenes/CMakeLists.txt: map_agreement.F).
add_executable(test_map_agreement test_map_agreement.cpp)
target_link_libraries(test_map_agreement PRIVATE visaccess_engine visaccess_gl visaccess_raycast visaccess_warnings)
