# analyze SCENES_DIR --json-dir OUT in one process (one oracle for every scene), then each
# result against its golden: sharing the oracle between scenes changes no answer.
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${VISACCESS} analyze ${SCENES} --json-dir ${OUT} --strip --backend osmesa
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the batch analysis exited ${rc}:\n${out}${err}")
endif()
file(GLOB scenes ${SCENES}/*.yaml)
set(failed "")
foreach(scene ${scenes})
  get_filename_component(stem ${scene} NAME_WE)
  execute_process(COMMAND ${VISACCESS} diff ${GOLDEN}/${stem}.json ${OUT}/${stem}.json
                  RESULT_VARIABLE rc OUTPUT_VARIABLE diff_out ERROR_VARIABLE diff_err)
  if(NOT rc EQUAL 0)
    message("${diff_out}${diff_err}")
    list(APPEND failed ${stem})
  endif()
endforeach()
list(LENGTH scenes n)
if(failed)
  message(FATAL_ERROR "batch results differ from their goldens: ${failed}")
endif()
message(STATUS "${n} scenes analysed in one process, every result as its golden")
