# Unit tests: plain executables built on check.hpp, one ctest entry each (label `unit`).
function(visaccess_unit_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE visaccess_engine visaccess_warnings ${ARGN})
  add_test(NAME unit.${name} COMMAND ${name})
  set_tests_properties(unit.${name} PROPERTIES LABELS unit
    ENVIRONMENT "VISACCESS_TEST_DATA=${CMAKE_CURRENT_SOURCE_DIR}/data")
endfunction()

visaccess_unit_test(test_geometry)
visaccess_unit_test(test_raycast visaccess_raycast)
visaccess_unit_test(test_loading)
visaccess_unit_test(test_compare)
visaccess_unit_test(test_analysis)
visaccess_unit_test(test_point_cloud)
visaccess_unit_test(test_octree)
visaccess_unit_test(test_capture)
visaccess_unit_test(test_range_sensor visaccess_raycast)
visaccess_unit_test(test_world_loading)

# Every oracle on one table of hand-counted cases; each GL backend in its own process.
add_executable(test_oracles test_oracles.cpp)
target_link_libraries(test_oracles PRIVATE visaccess_engine visaccess_gl visaccess_raycast visaccess_warnings)
foreach(oracle gl_osmesa gl_egl raycast)
  add_test(NAME unit.test_oracles.${oracle} COMMAND test_oracles ${oracle})
  set_tests_properties(unit.test_oracles.${oracle} PROPERTIES LABELS unit)
endforeach()
add_subdirectory(cli)
add_subdirectory(reliability)
