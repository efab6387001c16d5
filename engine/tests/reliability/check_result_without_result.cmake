# Issue 11 defect 6: `check --result` on a result lacking `result` ended with the JSON
# library's raw message and exit 1. Writes a real result of SCENE, removes its `result`
# member, and checks that check --result refuses it as bad input (exit 2) saying what is missing.
#   cmake -DVISACCESS=... -DSCENE=... -DOUT=... -P check_result_without_result.cmake
execute_process(COMMAND ${VISACCESS} analyze ${SCENE} --oracle raycast --json ${OUT}.full.json RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "analyze failed: ${rc}")
endif()
file(READ ${OUT}.full.json full)
string(JSON partial REMOVE "${full}" result)
file(WRITE ${OUT} "${partial}")
execute_process(COMMAND ${VISACCESS} check ${SCENE} --result ${OUT} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}--- exit code ${rc}")
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "expected exit code 2, got ${rc}")
endif()
if(NOT err MATCHES "visaccess: error: '[^']*' is not a complete visaccess/result-1 result: it has no 'result'")
  message(FATAL_ERROR "the message does not say what is missing")
endif()
