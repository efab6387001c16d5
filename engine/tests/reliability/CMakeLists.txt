# Reliability regression tests (issue 11): reproducers of crashes and hangs, limits, safe writes.
# Each runs the visaccess command line on a reproducer and checks what a user sees: the exit
# code the contract gives (0, 1 or 2; never a signal) and the message. A TIMEOUT on every test
# makes a hang a failure instead of a stuck CI job.
set(data ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(test_data ${CMAKE_CURRENT_SOURCE_DIR}/../data)
set(scenes ${CMAKE_CURRENT_BINARY_DIR}/scenes)
set(out ${PROJECT_BINARY_DIR}/reliability)
set(run_cli ${CMAKE_CURRENT_SOURCE_DIR}/../cli/run_cli.cmake)

function(reliability_test name)
  cmake_parse_arguments(T "" "RC;STDOUT;STDERR;ENV;CLEAN;TOUCH;GLOB;GLOB_COUNT;TIMEOUT" "COMMAND" ${ARGN})
  set(args -DRC=${T_RC})
  foreach(opt STDOUT STDERR CLEAN TOUCH GLOB GLOB_COUNT)
    if(DEFINED T_${opt})
      list(APPEND args "-D${opt}=${T_${opt}}")
    endif()
  endforeach()
  if(DEFINED T_ENV)
    list(APPEND args "-DENV=${T_ENV}")
  endif()
  string(REPLACE ";" "|" command "${T_COMMAND}")  # one argument; run_cli.cmake splits it again
  add_test(NAME reliability.${name} COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${command}" ${args} -P ${run_cli})
  if(NOT DEFINED T_TIMEOUT)
    set(T_TIMEOUT 60)
  endif()
  set_tests_properties(reliability.${name} PROPERTIES LABELS reliability TIMEOUT ${T_TIMEOUT})
endfunction()

# A scene whose only obstacle is the mesh `file` (in data/), analysed on the ray caster
# (bad input is refused while loading, before any oracle; good input needs no GL).
function(mesh_case name file rc stderr)
  set(MESH ${data}/${file})
  set(MESH_NAME ${file})
  set(TEST_DATA ${test_data})
  configure_file(${data}/obstacle_mesh.yaml.in ${scenes}/${name}.yaml @ONLY)
  reliability_test(mesh.${name} RC ${rc} STDERR "${stderr}" ${ARGN}
    COMMAND $<TARGET_FILE:visaccess> analyze ${scenes}/${name}.yaml --oracle raycast)
endfunction()

# --- Meshes (defects 1-4): PLY screened before assimp, every index checked ------------------
mesh_case(ply_ascii_cube_loads cube_ascii.ply 0 "")
mesh_case(ply_binary_little_endian_cube_loads cube_binary_le.ply 0 "")
mesh_case(ply_binary_big_endian_cube_loads cube_binary_be.ply 0 "")
mesh_case(ply_face_index_out_of_range face_index_out_of_range.ply 2
  "face_index_out_of_range.ply:24:7: error: face 5 of element 'face' names vertex 99999999, but the file declares 8 vertices")
mesh_case(ply_face_index_past_the_end face_index_past_the_end.ply 2
  "face_index_past_the_end.ply:24:7: error: face 5 of element 'face' names vertex 99999, but the file declares 8 vertices")
mesh_case(ply_binary_without_z binary_without_z.ply 2
  "binary_without_z.ply:4:1: error: element 'vertex' has no property z")
mesh_case(ply_binary_more_faces_than_present binary_more_faces_than_present.ply 2
  "binary_more_faces_than_present.ply:8:1: error: the file ends at byte offset [0-9]+ inside row 6 of element 'face'")
mesh_case(ply_binary_truncated binary_truncated.ply 2
  "binary_truncated.ply:8:1: error: the file ends at byte offset [0-9]+ inside row 4 of element 'face'")
mesh_case(ply_face_without_indices face_without_indices.ply 2
  "face_without_indices.ply:24:1: error: face 5 of element 'face' has 0 vertex indices; a face needs at least 3")
mesh_case(ply_ascii_truncated ascii_truncated.ply 2
  "ascii_truncated.ply:23:6: error: row 4 of element 'face' ends before its vertex_indices")
mesh_case(ply_no_end_header no_end_header.ply 2 "no_end_header.ply:10:1: error: unknown PLY header line '-0.05 -0.05 -0.05'"
  TIMEOUT 20)
mesh_case(ply_header_never_ends header_never_ends.ply 2
  "header_never_ends.ply:[0-9]+:1: error: the PLY header has no 'end_header' line within its first 65536 bytes" TIMEOUT 20)
mesh_case(obj_face_index_out_of_range obj_face_index_out_of_range.obj 2
  "obj_face_index_out_of_range.yaml:11:5: error: cannot read mesh '[^']*obj_face_index_out_of_range.obj': OBJ: vertex index out of range")

# --- Mesh limits: the message names the limit and how to raise it ---------------------------
mesh_case(mesh_file_size_limit cube_ascii.ply 2
  "mesh_file_size_limit.yaml:11:5: error: mesh file '[^']*cube_ascii.ply' is 436 bytes; the limit is 400 bytes \\(raise it with the environment variable VISACCESS_MAX_MESH_BYTES\\)"
  ENV "VISACCESS_MAX_MESH_BYTES=400")
mesh_case(mesh_triangle_limit cube_binary_le.ply 2
  "cube_binary_le.ply:8:1: error: at byte offset [0-9]+: more than 11 triangles by face 5 of element 'face'; the limit is 11 triangles \\(raise it with the environment variable VISACCESS_MAX_TRIANGLES\\)"
  ENV "VISACCESS_MAX_TRIANGLES=11")
mesh_case(mesh_triangle_limit_obj ../../data/objects/cube.obj 2
  "mesh_triangle_limit_obj.yaml:11:5: error: mesh '[^']*cube.obj' has more than 11 triangles; the limit is 11 triangles"
  ENV "VISACCESS_MAX_TRIANGLES=11")
mesh_case(mesh_limit_raised cube_ascii.ply 0 "" ENV "VISACCESS_MAX_MESH_BYTES=436;VISACCESS_MAX_TRIANGLES=12")
mesh_case(mesh_limit_malformed cube_ascii.ply 2
  "visaccess: error: VISACCESS_MAX_TRIANGLES must be a whole number above zero, got '-1'" ENV "VISACCESS_MAX_TRIANGLES=-1")
# The issue's case: a sparse STL far beyond the limit is refused by its size, unread (it took
# 4.1 GB of memory before). Made sparse at test time: 300 MiB on the file system, no blocks.
set(MESH ${out}/sparse_300MiB.stl)
set(MESH_NAME "a 300 MiB sparse STL")
set(TEST_DATA ${test_data})
configure_file(${data}/obstacle_mesh.yaml.in ${scenes}/sparse_stl.yaml @ONLY)
reliability_test(mesh.sparse_stl_beyond_the_default_limit RC 2
  STDERR "sparse_stl.yaml:11:5: error: mesh file '[^']*sparse_300MiB.stl' is 314572800 bytes \\(300 MiB\\); the limit is 268435456 bytes \\(256 MiB\\)"
  COMMAND sh -c "mkdir -p '${out}' && truncate -s 300M '${MESH}' && exec '$<TARGET_FILE:visaccess>' analyze '${scenes}/sparse_stl.yaml' --oracle raycast")
