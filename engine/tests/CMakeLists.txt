# Unit tests: plain executables built on check.hpp, one ctest entry each (label `unit`).
function(visaccess_unit_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE visaccess_engine visaccess_warnings ${ARGN})
  add_test(NAME unit.${name} COMMAND ${name})
  set_tests_properties(unit.${name} PROPERTIES LABELS unit
    ENVIRONMENT "VISACCESS_TEST_DATA=${CMAKE_CURRENT_SOURCE_DIR}/data")
endfunction()

visaccess_unit_test(test_geometry)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_loading.cpp) # TEMP while being written
  visaccess_unit_test(test_loading)
endif()
