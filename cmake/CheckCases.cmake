# One ctest entry per check.hpp case (engine/tests/check.hpp), as OctoMap registers its
# cases, found the way gtest_discover_tests finds Google Test's: after each build of the
# executable, `EXE --list` writes its case names to a file, and ctest reads that file
# when it starts, adding `PREFIX.CASE` run as `EXE --case CASE`. The list comes from the
# executable itself, so table rows registered at run time (add_case) are found as
# TEST_CASE macros are; nothing scans the sources.
#
#   visaccess_check_cases(TARGET PREFIX NAME LABELS L... [TIMEOUT S] [SKIP_RETURN_CODE N]
#                         [ENVIRONMENT VAR=VALUE...])
#
# TIMEOUT is per case (default 120 s: a release case takes at most a few seconds, the
# sanitize preset's ten times that). Before the executable is first built, ctest shows
# one failing entry PREFIX.NOT_BUILT instead of none.
set(visaccess_list_cases_script ${CMAKE_CURRENT_LIST_DIR}/list_check_cases.cmake)

function(visaccess_check_cases target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "PREFIX;TIMEOUT;SKIP_RETURN_CODE" "LABELS;ENVIRONMENT")
  if(NOT arg_PREFIX OR NOT arg_LABELS)
    message(FATAL_ERROR "visaccess_check_cases(${target}): PREFIX and LABELS are required")
  endif()
  if(NOT arg_TIMEOUT)
    set(arg_TIMEOUT 120)
  endif()
  set(list_file ${CMAKE_CURRENT_BINARY_DIR}/${target}.cases)
  add_custom_command(TARGET ${target} POST_BUILD
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:${target}> -DOUT=${list_file} -P ${visaccess_list_cases_script}
    COMMENT "Listing the cases of ${target}" VERBATIM)

  # Written into the include file as text; bracket arguments keep lists (a;b) whole.
  set(properties "LABELS [==[${arg_LABELS}]==] TIMEOUT ${arg_TIMEOUT}")
  if(arg_SKIP_RETURN_CODE)
    string(APPEND properties " SKIP_RETURN_CODE ${arg_SKIP_RETURN_CODE}")
  endif()
  if(arg_ENVIRONMENT)
    string(APPEND properties " ENVIRONMENT [==[${arg_ENVIRONMENT}]==]")
  endif()
  set(include_file ${CMAKE_CURRENT_BINARY_DIR}/${target}_cases.cmake)
  file(GENERATE OUTPUT ${include_file} CONTENT "\
if(EXISTS [==[${list_file}]==])
  file(STRINGS [==[${list_file}]==] cases)
  foreach(case IN LISTS cases)
    add_test(${arg_PREFIX}.\${case} [==[$<TARGET_FILE:${target}>]==] --case \${case})
    set_tests_properties(${arg_PREFIX}.\${case} PROPERTIES ${properties})
  endforeach()
else()
  add_test(${arg_PREFIX}.NOT_BUILT [==[${target} is not built: no case list at ${list_file}]==])
  set_tests_properties(${arg_PREFIX}.NOT_BUILT PROPERTIES LABELS [==[${arg_LABELS}]==])
endif()
")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${include_file})
endfunction()
