# Issue 11 defect 8: `--json F` wrote F.tmp first, following a symlink planted there. Plants
# F.tmp -> VICTIM, runs `analyze --json F`, and checks that F is the result, VICTIM was never
# created, and no temporary is left beside F.
#   cmake -DVISACCESS=... -DSCENE=... -DDIR=... -P json_through_a_planted_symlink.cmake
file(REMOVE_RECURSE ${DIR})
file(MAKE_DIRECTORY ${DIR})
file(CREATE_LINK ${DIR}/victim ${DIR}/out.json.tmp SYMBOLIC)
execute_process(COMMAND ${VISACCESS} analyze ${SCENE} --oracle raycast --json ${DIR}/out.json RESULT_VARIABLE rc
                OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "analyze failed (${rc}): ${err}")
endif()
if(EXISTS ${DIR}/victim)
  message(FATAL_ERROR "the result was written through the planted symlink")
endif()
file(READ ${DIR}/out.json result)
string(JSON format GET "${result}" format)
if(NOT format STREQUAL "visaccess/result-1")
  message(FATAL_ERROR "out.json is not the result")
endif()
file(GLOB left ${DIR}/.*.tmp)
if(left)
  message(FATAL_ERROR "temporaries left: ${left}")
endif()
