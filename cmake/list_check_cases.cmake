# Run after each build of a check.hpp test executable (cmake/CheckCases.cmake): writes its
# case names, one a line, to OUT. A registry defect (a name twice, a name ctest cannot
# carry) fails the build here, where it is cheapest to see.
execute_process(COMMAND ${EXE} --list OUTPUT_VARIABLE cases ERROR_VARIABLE error RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${EXE} --list failed (${rc}): ${error}")
endif()
if(cases STREQUAL "")
  message(FATAL_ERROR "${EXE} --list printed no case")
endif()
file(WRITE ${OUT}.new "${cases}")
file(COPY_FILE ${OUT}.new ${OUT} ONLY_IF_DIFFERENT)
file(REMOVE ${OUT}.new)
