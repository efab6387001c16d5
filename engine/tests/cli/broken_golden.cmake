# A deliberately broken golden must make the golden check fail with a readable diff.
# Copies GOLDEN with the first direction's object count lowered by 4000, runs
# `visaccess diff` on it against RESULT, and checks that the diff names that count, both
# values and the difference.
#   cmake -DVISACCESS=... -DGOLDEN=... -DRESULT=... -DOUT=... -P broken_golden.cmake
file(READ ${GOLDEN} golden)
string(JSON count GET "${golden}" directions 0 object occluded_samples)
string(JSON name GET "${golden}" directions 0 name)
math(EXPR broken "${count} - 4000")
string(JSON golden SET "${golden}" directions 0 object occluded_samples ${broken})
file(WRITE ${OUT} "${golden}")
execute_process(COMMAND ${VISACCESS} diff ${OUT} ${RESULT} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 1)
  message(FATAL_ERROR "a broken golden must fail: exit code ${rc}")
endif()
string(FIND "${out}" "directions[\"${name}\"].object.occluded_samples: expected ${broken}, got ${count} (differs by 4000" at)
if(at EQUAL -1)
  message(FATAL_ERROR "the diff does not say which count moved, and by how much")
endif()
