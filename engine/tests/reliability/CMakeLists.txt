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
  cmake_parse_arguments(PARSE_ARGV 1 T "" "RC;STDOUT;STDERR;ENV;CLEAN;TOUCH;GLOB;GLOB_COUNT;TIMEOUT" "COMMAND")
  set(args -DRC=${T_RC})
  # A ';' (in a pattern, or between ENV's variables) must stay inside its one argument.
  foreach(opt STDOUT STDERR CLEAN TOUCH GLOB GLOB_COUNT ENV)
    if(DEFINED T_${opt})
      string(REPLACE ";" "\\;" value "${T_${opt}}")
      list(APPEND args "-D${opt}=${value}")
    endif()
  endforeach()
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
  cmake_parse_arguments(PARSE_ARGV 4 M "" "ENV;TIMEOUT" "")
  set(more "")
  foreach(opt ENV TIMEOUT)
    if(DEFINED M_${opt})
      string(REPLACE ";" "\\;" value "${M_${opt}}")
      list(APPEND more ${opt} "${value}")
    endif()
  endforeach()
  set(MESH ${data}/${file})
  set(MESH_NAME ${file})
  set(TEST_DATA ${test_data})
  configure_file(${data}/obstacle_mesh.yaml.in ${scenes}/${name}.yaml @ONLY)
  reliability_test(mesh.${name} RC ${rc} STDERR "${stderr}" ${more}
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
# OBJ screened before assimp (its importer leaks the meshes it built when an index is out of range).
mesh_case(obj_face_index_out_of_range obj_face_index_out_of_range.obj 2
  "obj_face_index_out_of_range.obj:16:9: error: corner '99999' names vertex 99999, but 8 vertices come before this line")
mesh_case(obj_corners_of_every_form_load obj_corners_of_every_form.obj 0 "")
mesh_case(obj_relative_index_out_of_range obj_relative_index_out_of_range.obj 2
  "obj_relative_index_out_of_range.obj:5:9: error: corner '-4' names vertex -4 \\(counted back from the last\\), but 3 vertices come before this line")
mesh_case(obj_face_before_its_vertices obj_face_before_its_vertices.obj 2
  "obj_face_before_its_vertices.obj:2:3: error: corner '1' names vertex 1, but 0 vertices come before this line")
mesh_case(obj_normal_index_out_of_range obj_normal_index_out_of_range.obj 2
  "obj_normal_index_out_of_range.obj:6:13: error: corner '3//2' names normal 2, but 1 normal comes before this line")
mesh_case(obj_index_with_leading_zero obj_index_with_leading_zero.obj 2
  "obj_index_with_leading_zero.obj:5:5: error: expected a corner 'v', 'v/t', 'v/t/n' or 'v//n' of indices")
mesh_case(obj_line_continuation obj_line_continuation.obj 2
  "obj_line_continuation.obj:5:7: error: a line continued with '.' is not supported")

# --- Mesh limits: the message names the limit and how to raise it ---------------------------
mesh_case(mesh_file_size_limit cube_ascii.ply 2
  "mesh_file_size_limit.yaml:11:5: error: mesh file '[^']*cube_ascii.ply' is 436 bytes; the limit is 400 bytes \\(raise it with the environment variable VISACCESS_MAX_MESH_BYTES\\)"
  ENV "VISACCESS_MAX_MESH_BYTES=400")
mesh_case(mesh_triangle_limit cube_binary_le.ply 2
  "cube_binary_le.ply:8:1: error: at byte offset [0-9]+: more than 11 triangles by face 5 of element 'face'; the limit is 11 triangles \\(raise it with the environment variable VISACCESS_MAX_TRIANGLES\\)"
  ENV "VISACCESS_MAX_TRIANGLES=11")
mesh_case(mesh_triangle_limit_obj ../../data/objects/cube.obj 2
  "cube.obj:[0-9]+:1: error: more than 11 triangles by this face; the limit is 11 triangles \\(raise it with the environment variable VISACCESS_MAX_TRIANGLES\\)"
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

# --- Grippers from URDF (io/urdf_gripper.cpp): each bad input exit 2 at its FILE:LINE:COL ------
# urdf_case(NAME RC STDERR [FILE f] [PACKAGES p] [ROOT r] [JOINTS j] [FRAME f] [MORE lines]):
# writes scenes/urdf_NAME_gripper.yaml, the good urdf: block of data/urdf/hand.urdf with the
# keys given replaced (its lines: file 5, packages 6, root 7, joints 8, frame 9,
# finger_length 10, MORE from 11), and a scene of the box with it, analysed on the ray caster
# (bad input is refused while loading).
function(urdf_case name rc stderr)
  cmake_parse_arguments(PARSE_ARGV 3 U "" "FILE;PACKAGES;ROOT;JOINTS;FRAME;MORE" "")
  set(defaults FILE "${data}/urdf/hand.urdf" PACKAGES "{pkg: ${test_data}/objects}" ROOT hand
               JOINTS "{finger_joint: 0.02}" FRAME "{origin: [0, 0, 0], approach: [0, 0, 1], closing: [1, 0, 0]}" MORE "")
  while(defaults)
    list(POP_FRONT defaults key value)
    if(NOT DEFINED U_${key})
      set(U_${key} "${value}")
    endif()
  endwhile()
  file(WRITE ${scenes}/urdf_${name}_gripper.yaml "format: visaccess/gripper-1
# Generated by engine/tests/reliability/CMakeLists.txt (case urdf.${name}).
id: t
urdf:
  file: ${U_FILE}
  packages: ${U_PACKAGES}
  root: ${U_ROOT}
  joints: ${U_JOINTS}
  frame: ${U_FRAME}
  finger_length: 0.04
${U_MORE}")
  file(WRITE ${scenes}/urdf_${name}.yaml "format: visaccess/scene-1
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper: urdf_${name}_gripper.yaml
target: box
objects:
  - {id: box, model: ${test_data}/objects/box.yaml}
")
  reliability_test(urdf.${name} RC ${rc} STDERR "${stderr}"
    COMMAND $<TARGET_FILE:visaccess> analyze ${scenes}/urdf_${name}.yaml --oracle raycast)
endfunction()
set(urdf_data ${data}/urdf)
urdf_case(good_hand_loads 0 "")
urdf_case(missing_mesh 2
  "missing_mesh.urdf:18:17: error: mesh 'package://pkg/no_such_mesh.stl' of link 'finger' is missing: '[^']*no_such_mesh.stl' does not exist or is not a regular file"
  FILE ${urdf_data}/missing_mesh.urdf)
urdf_case(unknown_root_link 2
  "urdf_unknown_root_link_gripper.yaml:7:3: error: the URDF '[^']*hand.urdf' has no link 'no_such_link' \\(its links: finger, hand\\)"
  ROOT no_such_link)
urdf_case(unknown_joint 2
  "urdf_unknown_joint_gripper.yaml:8:12: error: the URDF '[^']*hand.urdf' has no joint 'no_such_joint'"
  JOINTS "{no_such_joint: 0}")
urdf_case(joint_beyond_its_limits 2
  "urdf_joint_beyond_its_limits_gripper.yaml:8:12: error: joint 'finger_joint' at 0.05 is beyond its limits \\[0, 0.04\\] \\([^ ]*hand.urdf:9\\)"
  JOINTS "{finger_joint: 0.05}")
urdf_case(joint_not_below_the_root 2
  "urdf_joint_not_below_the_root_gripper.yaml:8:12: error: joint 'finger_joint' does not move the gripper: it is not below the root link 'finger'"
  ROOT finger)
urdf_case(frame_closing_parallel_to_approach 2
  "urdf_frame_closing_parallel_to_approach_gripper.yaml:9:51: error: the closing axis is parallel to the approach"
  FRAME "{origin: [0, 0, 0], approach: [0, 0, 1], closing: [0, 0, -2]}")
urdf_case(xacro_file_refused 2
  "urdf_xacro_file_refused_gripper.yaml:5:3: error: '[^']*hand.urdf.xacro' is a xacro file: expand it first with ROS's xacro \\('xacro hand.urdf.xacro > hand.urdf'\\) and name the .urdf"
  FILE ${urdf_data}/hand.urdf.xacro)
urdf_case(xacro_expression_refused 2
  "xacro_element.urdf:18:17: error: this is a xacro file \\(the attribute size=.* is a xacro expression\\), not a URDF: expand it first with ROS's xacro"
  FILE ${urdf_data}/xacro_element.urdf)
urdf_case(xml_not_well_formed 2
  "bad_xml.urdf:8:3: error: the URDF is not well-formed XML: Error reading end tag."
  FILE ${urdf_data}/bad_xml.urdf)
urdf_case(urdfdom_refuses_a_revolute_joint_without_limits 2
  "revolute_without_limits.urdf:9:3: error: urdfdom cannot read the URDF: Joint \\[finger_joint\\] is of type REVOLUTE but it does not specify limits; joint xml is not initialized correctly"
  FILE ${urdf_data}/revolute_without_limits.urdf)
# urdfdom logs this one and drops the <collision> (a model still comes back): refused here.
urdf_case(a_dropped_collision_is_refused 2
  "bad_box_size.urdf:16:3: error: urdfdom cannot read the URDF: Unable to parse component \\[x\\] to a double \\(while parsing a vector value\\); Could not parse collision element for Link \\[finger\\]"
  FILE ${urdf_data}/bad_box_size.urdf)
urdf_case(negative_sphere_radius 2
  "negative_radius.urdf:18:17: error: the sphere of link 'finger' must have a radius above zero and at most 10000 m, got -0.01"
  FILE ${urdf_data}/negative_radius.urdf)
urdf_case(open_finger_mesh 2
  "open_mesh.urdf:18:17: error: mesh '[^']*open_cube.obj' of link 'finger' must be closed and outward-wound \\(the gripper test sweeps a closed body's back faces\\), but it is not closed: open edge"
  FILE ${urdf_data}/open_mesh.urdf)
urdf_case(unknown_package 2
  "unknown_package.urdf:18:17: error: mesh 'package://no_such_package/cube.obj' of link 'finger': package 'no_such_package' is neither in the gripper's 'packages' nor in a folder of ROS_PACKAGE_PATH"
  FILE ${urdf_data}/unknown_package.urdf)
urdf_case(mimic_of_an_unknown_joint 2
  "mimic_unknown.urdf:15:5: error: joint 'finger_joint' mimics joint 'no_such_joint', which the URDF has not"
  FILE ${urdf_data}/mimic_unknown.urdf JOINTS "{}")
urdf_case(missing_urdf_file 2
  "urdf_missing_urdf_file_gripper.yaml:5:3: error: URDF file '[^']*no_such.urdf' does not exist or is not a regular file"
  FILE ${urdf_data}/no_such.urdf)
urdf_case(unknown_key_in_the_block 2
  "urdf_unknown_key_in_the_block_gripper.yaml:11:3: error: unknown key 'frmae'" MORE "  frmae: {}\n")
# Deep nesting is refused before TinyXML (which recurses per level) parses it.
string(REPEAT "<a>" 100 nested_open)
string(REPEAT "</a>" 100 nested_close)
file(WRITE ${out}/too_deep.urdf "<robot name=\"r\">${nested_open}${nested_close}<link name=\"hand\"/></robot>\n")
urdf_case(nesting_too_deep 2
  "too_deep.urdf:1:206: error: the URDF's elements nest deeper than 64 levels" FILE ${out}/too_deep.urdf)
# The shipped Panda's <visual> meshes (.dae) are not shipped: geometry: visual names the first.
set(panda ${PROJECT_SOURCE_DIR}/scenes/robots/panda_description)
urdf_case(panda_visual_meshes_are_not_shipped 2
  "panda.urdf:174:17: error: mesh 'package://moveit_resources_panda_description/meshes/visual/hand.dae' of link 'panda_hand' is missing"
  FILE ${panda}/urdf/panda.urdf PACKAGES "{moveit_resources_panda_description: ${panda}}" ROOT panda_hand
  JOINTS "{panda_finger_joint1: 0.04}" MORE "  geometry: visual\n")

# --- Safe writes (defects 7, 8): core/safe_write ---------------------------------------------
# --- the check header: a skip after a failed check fails (issue 27) -------------------------
add_executable(check_header_cases check_header_cases.cpp)
target_include_directories(check_header_cases PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
reliability_test(check_header_skip_after_a_failure_fails RC 1
  COMMAND $<TARGET_FILE:check_header_cases> --case skip_after_a_failed_check
  STDOUT "0 passed, 1 failed, 0 skipped" STDERR "skipped \\(no GL here\\) after 1 failed check")
reliability_test(check_header_skip_alone_skips RC 77
  COMMAND $<TARGET_FILE:check_header_cases> --case skip_alone
  STDOUT "0 passed, 0 failed, 1 skipped")
reliability_test(check_header_skip_after_passed_checks_skips RC 77
  COMMAND $<TARGET_FILE:check_header_cases> --case skip_after_passed_checks
  STDOUT "0 passed, 0 failed, 1 skipped")

add_executable(test_safe_write test_safe_write.cpp)
target_link_libraries(test_safe_write PRIVATE visaccess_engine visaccess_warnings Threads::Threads)
target_include_directories(test_safe_write PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
visaccess_check_cases(test_safe_write PREFIX reliability.test_safe_write LABELS reliability TIMEOUT 60 SKIP_RETURN_CODE 77)

# --- Huge numbers (defect 5): refused on load, the limit in the message ----------------------
reliability_test(huge_contact_point RC 2
  COMMAND $<TARGET_FILE:visaccess> analyze ${data}/huge_contact_point.yaml --oracle raycast
  STDERR "huge_contact_point_object.yaml:8:31: error: expected a coordinate of at most 10000 m \\(the limit on every coordinate and length\\) in magnitude, got 1e19")
reliability_test(huge_gripper_opening RC 2
  COMMAND $<TARGET_FILE:visaccess> analyze ${data}/huge_gripper_opening.yaml --oracle raycast
  STDERR "huge_gripper_opening.yaml:8:5: error: expected a length of at most 10000 m \\(the limit on every coordinate and length\\), got 1e308")

reliability_test(resolution_option_larger_than_the_workspace RC 2
  COMMAND $<TARGET_FILE:visaccess> analyze ${PROJECT_SOURCE_DIR}/scenes/paper_cereal_box.yaml --oracle raycast --resolution 0.7
  STDERR "visaccess: error: --resolution 0.7: resolution 0.7 m is larger than the workspace: the limit is its smallest edge, 0.6 m")

# --- Result JSON (defect 6): depth-limited reading, incomplete results are bad input ---------
set(paper ${PROJECT_SOURCE_DIR}/scenes/paper_cereal_box.yaml)
string(REPEAT "[" 100000 open)
string(REPEAT "]" 100000 close)
file(WRITE ${out}/nested_100000.json "${open}${close}\n")
reliability_test(diff_of_json_nested_100000_deep RC 2
  COMMAND $<TARGET_FILE:visaccess> diff ${out}/nested_100000.json ${out}/nested_100000.json
  STDERR "visaccess: error: '[^']*nested_100000.json' nests deeper than 64 levels")
reliability_test(check_result_nested_100000_deep RC 2
  COMMAND $<TARGET_FILE:visaccess> check ${paper} --result ${out}/nested_100000.json
  STDERR "visaccess: error: '[^']*nested_100000.json' nests deeper than 64 levels")
add_test(NAME reliability.check_result_without_result
  COMMAND ${CMAKE_COMMAND} -DVISACCESS=$<TARGET_FILE:visaccess> -DSCENE=${paper} -DOUT=${out}/without_result.json
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_result_without_result.cmake)
set_tests_properties(reliability.check_result_without_result PROPERTIES LABELS reliability TIMEOUT 120)

# --- compare's folder (defect 7): the scene's name made a safe file name ---------------------
# Run from a folder two levels down (${out}/compare/cwd/here): the old code wrote through
# visaccess-compare/../../escaped/, that is ${out}/compare/cwd/escaped/q00_-z_object_diff.png.
file(MAKE_DIRECTORY ${out}/compare/cwd/here)
reliability_test(compare_name_cannot_climb_out RC 1
  COMMAND $<TARGET_FILE:visaccess> compare ${data}/compare_name_escapes.yaml
  CLEAN ${out}/compare/cwd/here/visaccess-compare
  GLOB ${out}/compare/cwd/here/visaccess-compare/_.._.._escaped/q00_-z_object_diff.png GLOB_COUNT 1
  STDOUT "COUNTS DIFFER -> visaccess-compare/_.._.._escaped/q00_-z_object_diff.png")
set_tests_properties(reliability.compare_name_cannot_climb_out PROPERTIES WORKING_DIRECTORY ${out}/compare/cwd/here)
# Nothing there: not the folder, not a file in it (a file planted there fails this test).
reliability_test(compare_name_wrote_nothing_outside RC 0
  COMMAND ${CMAKE_COMMAND} -E true
  GLOB ${out}/compare/cwd/escaped GLOB_COUNT 0)
set_tests_properties(reliability.compare_name_wrote_nothing_outside PROPERTIES DEPENDS reliability.compare_name_cannot_climb_out)

# --- --json (defect 8): unique temporary, never through a symlink, a folder is bad input -----
file(MAKE_DIRECTORY ${out}/json/a_folder)
reliability_test(json_to_a_folder RC 2
  COMMAND $<TARGET_FILE:visaccess> analyze ${paper} --oracle raycast --json ${out}/json/a_folder
  STDERR "visaccess: error: --json [^ ]*a_folder: it is a folder; name a file to write the result to"
  GLOB ${out}/json/*.tmp GLOB_COUNT 0)
add_test(NAME reliability.json_through_a_planted_symlink
  COMMAND ${CMAKE_COMMAND} -DVISACCESS=$<TARGET_FILE:visaccess> -DSCENE=${paper} -DDIR=${out}/json/planted
          -P ${CMAKE_CURRENT_SOURCE_DIR}/json_through_a_planted_symlink.cmake)
set_tests_properties(reliability.json_through_a_planted_symlink PROPERTIES LABELS reliability TIMEOUT 120)

# --- MoveIt .scene files: every malformed line an error at FILE:LINE:COL, exit 2 ------------
# A scene whose only obstacle is the MoveIt scene `file` (in data/moveit/), on the ray caster.
function(moveit_case name file rc stderr)
  set(SCENE ${data}/moveit/${file})
  set(SCENE_NAME ${file})
  set(TEST_DATA ${test_data})
  configure_file(${data}/moveit_obstacle.yaml.in ${scenes}/moveit_${name}.yaml @ONLY)
  reliability_test(moveit.${name} RC ${rc} STDERR "${stderr}"
    COMMAND $<TARGET_FILE:visaccess> analyze ${scenes}/moveit_${name}.yaml --oracle raycast)
endfunction()
moveit_case(one_box_loads one_box_loads.scene 0 "")
moveit_case(truncated truncated.scene 2
  "truncated.scene:8:1: error: the file ends where the box z size of shape 0 of object 'box' was expected")
moveit_case(more_shapes_than_present more_shapes_than_present.scene 2
  "more_shapes_than_present.scene:5:1: error: the shape count of object 'box' is 3, more than the [0-9]+ bytes left in the file can hold")
moveit_case(mesh_fewer_triangles_than_declared mesh_fewer_triangles_than_declared.scene 2
  "mesh_fewer_triangles_than_declared.scene:17:1: error: expected the colour's blue of shape 0 of object 'm' \\(a number\\), got '.'")
moveit_case(non_finite_position non_finite_position.scene 2
  "non_finite_position.scene:3:5: error: the z of the pose of object 'box' must be a finite number, got 'inf'")
moveit_case(unknown_shape unknown_shape.scene 2
  "unknown_shape.scene:6:1: error: unknown shape type 'capsule' for shape 0 of object 'thing' \\(MoveIt writes box, cylinder, sphere, cone, mesh and plane\\)")
moveit_case(plane_shape plane_shape.scene 2
  "plane_shape.scene:6:1: error: a plane shape \\(shape 0 of object 'floor'\\) is infinite")
moveit_case(negative_radius negative_radius.scene 2
  "negative_radius.scene:7:1: error: the cylinder radius of shape 0 of object 'can' must be above zero and at most 10000 m, got -0.04")
moveit_case(triangle_index_out_of_range triangle_index_out_of_range.scene 2
  "triangle_index_out_of_range.scene:15:5: error: corner 2 of triangle 3 of shape 0 of object 'm' names vertex 4, but the mesh has 4 vertices \\(0 to 3\\)")
moveit_case(missing_end_marker missing_end_marker.scene 2
  "missing_end_marker.scene:12:1: error: the file ends without the '.' line that closes a MoveIt scene")
moveit_case(pose_line_in_an_older_format_file pose_line_in_an_older_format_file.scene 2
  "pose_line_in_an_older_format_file.scene:10:3: error: expected '\\* ID' \\(an object\\) or '.' \\(the end of the scene\\), got '0' \\(read in the older format, without object pose lines, because line 3 holds no space, as MoveIt decides\\)")
moveit_case(zero_quaternion zero_quaternion.scene 2
  "zero_quaternion.scene:4:1: error: the quaternion \\(x y z w\\) of the pose of object 'box' has norm 0")
moveit_case(missing_file no_such.scene 2
  "moveit_missing_file.yaml:11:5: error: MoveIt scene '[^']*no_such.scene' does not exist or is not a regular file")

# --- Fuzz findings (engine/fuzz, scripts/fuzz): every finding, and the seeds, replayed --------
# The libFuzzer targets' own sources, run without libFuzzer by replay_main.cpp: a finding
# aborts again, as it did under the fuzzer (and, under the sanitize preset, leaks and
# undefined behaviour are caught too). data/fuzz/README.md lists what each input did.
set(fuzz_sources ${PROJECT_SOURCE_DIR}/engine/fuzz)
set(fuzz_seeds_scene ${PROJECT_SOURCE_DIR}/scenes ${test_data}/scenes)
set(fuzz_seeds_object ${PROJECT_SOURCE_DIR}/scenes/objects ${test_data}/objects)
set(fuzz_seeds_gripper ${PROJECT_SOURCE_DIR}/scenes/grippers ${test_data}/grippers)
set(fuzz_seeds_mesh ${PROJECT_SOURCE_DIR}/scenes/meshes ${data})
set(fuzz_seeds_point_cloud ${fuzz_sources}/seeds/point_cloud)
set(fuzz_seeds_result ${PROJECT_SOURCE_DIR}/golden ${test_data}/results)
set(fuzz_seeds_moveit_scene ${PROJECT_SOURCE_DIR}/scenes/moveit ${data}/moveit)
set(fuzz_seeds_urdf ${fuzz_sources}/seeds/urdf)
foreach(target scene object gripper mesh point_cloud result moveit_scene urdf)
  add_executable(fuzz_replay_${target} ${fuzz_sources}/fuzz_${target}.cpp ${fuzz_sources}/replay_main.cpp)
  target_link_libraries(fuzz_replay_${target} PRIVATE visaccess_engine visaccess_warnings yaml-cpp)
  target_compile_definitions(fuzz_replay_${target} PRIVATE VISACCESS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set(inputs ${fuzz_seeds_${target}})
  if(EXISTS ${data}/fuzz/${target})
    list(APPEND inputs ${data}/fuzz/${target})
  endif()
  add_test(NAME reliability.fuzz_replay.${target} COMMAND fuzz_replay_${target} ${inputs})
  set_tests_properties(reliability.fuzz_replay.${target} PROPERTIES LABELS reliability TIMEOUT 120)
endforeach()

# --- Work limits: a small file may not ask for hours of queries or pixels --------------------
# Writes scenes/NAME.yaml and its object NAME_object.yaml: a box target alone in the
# workspace, with COUNT access instances, each the line ACCESS (@i@ becomes its number).
function(generated_scene name count box workspace analysis gripper access)
  set(lines "")
  math(EXPR last "${count} - 1")
  foreach(i RANGE ${last})
    string(REPLACE "@i@" "${i}" line "${access}")
    string(APPEND lines "${line}\n")
  endforeach()
  file(WRITE ${scenes}/${name}_object.yaml "format: visaccess/object-1
# Generated by engine/tests/reliability/CMakeLists.txt: ${count} access instances.
id: box
shape: {box: {size: ${box}}}
accessibility:
${lines}")
  file(WRITE ${scenes}/${name}.yaml "format: visaccess/scene-1
# Generated by engine/tests/reliability/CMakeLists.txt: the box of ${name}_object.yaml alone.
workspace: ${workspace}
analysis: ${analysis}
gripper: ${gripper}
target: box
objects:
  - {id: box, model: ${name}_object.yaml}
")
endfunction()

# The issue's case, generated here: 200 access instances of 10000 samples each in a 25 KB
# object file (2000200 queries, about an hour on the ray caster). Nothing is in the way, so in
# far mode the first direction's first sample is accessible after 2 queries: the count is
# conservative (it ignores far mode), and with the limit raised the run ends at once.
generated_scene(many_access 200 "[0.03, 0.06, 0.02]" "{min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}"
  "{resolution: 0.005, mode: far}" ${test_data}/grippers/small.yaml
  "- {name: a@i@, direction: [0,0,-1], contact_curve: {points: [[0,-0.02,0.01],[0,0.02,0.01]], closing: [1,0,0], samples: 10000}}")
set(many_access_refused "many_access.yaml: the analysis may ask up to 2000200 occlusion queries \\(200 access instances, 2000000 contact samples at 1 query each\\); the limit is")
# Refused in ~1 s in a release build; reading the 2 million samples takes ~15 s under ASan.
foreach(command analyze check compare)
  reliability_test(work.query_limit_refuses_${command} RC 2 TIMEOUT 60
    COMMAND $<TARGET_FILE:visaccess> ${command} ${scenes}/many_access.yaml
    STDERR "visaccess: error: [^ ]*${many_access_refused} 100000 \\(raise it with --max-queries N\\)")
endforeach()
reliability_test(work.query_limit_one_below_the_count RC 2 TIMEOUT 60
  COMMAND $<TARGET_FILE:visaccess> analyze ${scenes}/many_access.yaml --oracle raycast --max-queries 2000199
  STDERR "${many_access_refused} 2000199 ")
# Under the sanitize preset (loading, then the pixel count of 2 million samples) ~90 s.
reliability_test(work.query_limit_raised_to_the_count RC 0 TIMEOUT 180
  COMMAND $<TARGET_FILE:visaccess> analyze ${scenes}/many_access.yaml --oracle raycast --max-queries 2000200
  STDOUT "accessible along a0 at sample 4999")
# Memory while loading: every object's samples count against one scene-wide limit, refused
# at the `samples` key that passes it (the third access instance here: 3 x 10000 > 25000).
reliability_test(work.contact_sample_limit RC 2 TIMEOUT 20
  COMMAND $<TARGET_FILE:visaccess> analyze ${scenes}/many_access.yaml ENV "VISACCESS_MAX_CONTACT_SAMPLES=25000"
  STDERR "many_access_object.yaml:8:109: error: the scene's contact samples pass 25000 here; the limit is 25000 contact samples in a scene \\(raise it with the environment variable VISACCESS_MAX_CONTACT_SAMPLES\\)")
reliability_test(work.contact_sample_limit_malformed RC 2
  COMMAND $<TARGET_FILE:visaccess> analyze ${scenes}/many_access.yaml ENV "VISACCESS_MAX_CONTACT_SAMPLES=0"
  STDERR "visaccess: error: VISACCESS_MAX_CONTACT_SAMPLES must be a whole number above zero, got '0'")
reliability_test(work.query_limit_malformed RC 2
  COMMAND $<TARGET_FILE:visaccess> analyze ${scenes}/many_access.yaml --max-queries 0
  STDERR "visaccess: error: --max-queries must be a whole number above zero, got '0'")
# Few queries over many large views: 40 access instances of one sample each, every one
# viewing a 0.9 m box at 0.3 mm (3000 x 3000 pixels: two environment passes and the object's
# query over them), about 1.2e9 pixels in all. The gripper (opening 1 m) clears the box, so
# far mode stops after the first direction when the limit is raised.
generated_scene(many_views 40 "[0.9, 0.9, 0.9]" "{min: [-0.6, -0.6, -0.6], max: [0.6, 0.6, 0.6]}"
  "{resolution: 0.0003, mode: far}"
  "{id: wide, parallel_jaw: {opening: 1.0, finger: {length: 0.04, width: 0.02, thickness: 0.01}, palm: {size: [1.05, 0.02, 0.02]}}}"
  "- {name: v@i@, direction: [0,0,-1], contact_curve: {points: [[0,0,0.45]], closing: [1,0,0]}}")
reliability_test(work.pixel_limit_refuses RC 2 TIMEOUT 20
  COMMAND $<TARGET_FILE:visaccess> analyze ${scenes}/many_views.yaml
  STDERR "visaccess: error: [^ ]*many_views.yaml: the analysis may cover up to [0-9]+ pixels \\(40 access instances, 40 contact samples at 1 query each\\); the limit is 1000000000 \\(raise it with --max-pixels N\\)")
reliability_test(work.pixel_limit_raised RC 0 TIMEOUT 120
  COMMAND $<TARGET_FILE:visaccess> analyze ${scenes}/many_views.yaml --oracle raycast --max-pixels 2000000000
  STDOUT "accessible along v0 at sample 0")

# --- GL robustness: each failure simulated on the real code path, never read as 0 samples ----
# No library: libOSMesa and libEGL are opened at run time (core/system_library.hpp), so a
# machine without them runs the ray caster and says what a GL command lacks. The library
# named here does not exist, as on a machine without the package; the ray caster still runs.
foreach(backend osmesa egl)
  string(TOUPPER ${backend} upper)
  reliability_test(gl.${backend}_library_missing RC 3
    COMMAND $<TARGET_FILE:visaccess> analyze ${paper} --backend ${backend}
    ENV "VISACCESS_${upper}_LIBRARY=${out}/no_such_lib${backend}.so"
    STDERR "visaccess: error: no GL context: ${backend}: cannot load [^ ]*no_such_lib${backend}.so \\([^)]*No such file or directory\\); install [^,]+, or name the library with VISACCESS_${upper}_LIBRARY")
  reliability_test(gl.${backend}_library_missing_raycast_runs RC 0
    COMMAND $<TARGET_FILE:visaccess> analyze ${paper} --oracle raycast
    ENV "VISACCESS_${upper}_LIBRARY=${out}/no_such_lib${backend}.so"
    STDOUT "accessible along -y at sample 4")
endforeach()

# No Embree: it is opened at run time too (oracle/raycast/embree_api.hpp). The ray caster
# says what it lacks (exit 1); GL still runs.
reliability_test(raycast.embree_library_missing RC 1
  COMMAND $<TARGET_FILE:visaccess> analyze ${paper} --oracle raycast
  ENV "VISACCESS_EMBREE_LIBRARY=${out}/no_such_libembree.so"
  STDERR "visaccess: error: the ray caster: cannot load [^ ]*no_such_libembree.so \\([^)]*No such file or directory\\); install libembree3-3, or name the library with VISACCESS_EMBREE_LIBRARY")
reliability_test(raycast.embree_library_missing_gl_runs RC 0
  COMMAND $<TARGET_FILE:visaccess> analyze ${paper}
  ENV "VISACCESS_EMBREE_LIBRARY=${out}/no_such_libembree.so"
  STDOUT "accessible along -y at sample 4")

# No assimp: opened at run time (io/mesh_file.cpp) when a scene names a mesh file, which
# then says what it lacks (exit 1); a scene of primitive shapes does not need it.
reliability_test(io.assimp_library_missing RC 1
  COMMAND $<TARGET_FILE:visaccess> analyze ${PROJECT_SOURCE_DIR}/scenes/mesh_hex_prism_target.yaml
  ENV "VISACCESS_ASSIMP_LIBRARY=${out}/no_such_libassimp.so"
  STDERR "visaccess: error: mesh files: cannot load [^ ]*no_such_libassimp.so \\([^)]*No such file or directory\\); install libassimp5, or name the library with VISACCESS_ASSIMP_LIBRARY")
reliability_test(io.assimp_library_missing_primitives_run RC 0
  COMMAND $<TARGET_FILE:visaccess> analyze ${paper}
  ENV "VISACCESS_ASSIMP_LIBRARY=${out}/no_such_libassimp.so"
  STDOUT "accessible along -y at sample 4")

# No driver: OSMesa and EGL with a GALLIUM_DRIVER that Mesa does not have (Mesa 22's OSMesa
# crashed on it: SIGSEGV inside OSMesaCreateContextAttribs), and EGL with no vendor library
# for glvnd to load (libegl-mesa0 missing). Real conditions, no shim: exit 3, naming what is missing.
reliability_test(gl.osmesa_without_its_driver RC 3
  COMMAND $<TARGET_FILE:visaccess> analyze ${paper} --backend osmesa
  ENV "GALLIUM_DRIVER=no_such_driver"
  STDERR "visaccess: error: no GL context: osmesa: GALLIUM_DRIVER=no_such_driver names no driver that OSMesa has \\(llvmpipe, softpipe\\)")
reliability_test(gl.egl_without_its_driver RC 3
  COMMAND $<TARGET_FILE:visaccess> analyze ${paper} --backend egl
  ENV "GALLIUM_DRIVER=no_such_driver;VISACCESS_EGL_DEVICE=software;ASAN_OPTIONS=detect_leaks=0"
  STDERR "visaccess: error: no GL context: egl: no GPU EGL device and no surfaceless platform \\(is libegl-mesa0 installed\\?\\)")
reliability_test(gl.egl_without_a_vendor_library RC 3
  COMMAND $<TARGET_FILE:visaccess> analyze ${paper} --backend egl
  ENV "__EGL_VENDOR_LIBRARY_FILENAMES=${out}/no_such_vendor.json;ASAN_OPTIONS=detect_leaks=0"
  STDERR "visaccess: error: no GL context: egl: no GPU EGL device and no surfaceless platform \\(is libegl-mesa0 installed\\?\\)")

# Faults inside GL, injected by gl_fault_shim.c (LD_PRELOAD: it wraps the context's
# GetProcAddress, so the oracle and the driver stay the product's own): an incomplete
# framebuffer, a query that never began, a query result that cannot be read. Each is exit 1
# with GL's own error, on both backends; without a fault the shim changes nothing.
add_library(visaccess_gl_fault_shim MODULE gl_fault_shim.c)
target_link_libraries(visaccess_gl_fault_shim PRIVATE ${CMAKE_DL_LIBS})
# The preloaded shim comes before the sanitizers' runtime in a sanitize build; EGL's driver
# leaves leaks LSan cannot attribute (lsan.supp says why): both checks off for these runs.
set(shim_env "LD_PRELOAD=$<TARGET_FILE:visaccess_gl_fault_shim>;ASAN_OPTIONS=verify_asan_link_order=0:detect_leaks=0")
foreach(backend osmesa egl)
  reliability_test(gl.${backend}_through_the_fault_shim_without_a_fault RC 0
    COMMAND $<TARGET_FILE:visaccess> analyze ${paper} --backend ${backend} ENV "${shim_env};VISACCESS_EGL_DEVICE=software"
    STDOUT "accessible along -y at sample 4")
  reliability_test(gl.${backend}_framebuffer_incomplete RC 1
    COMMAND $<TARGET_FILE:visaccess> analyze ${paper} --backend ${backend}
    ENV "${shim_env};VISACCESS_EGL_DEVICE=software;VISACCESS_GL_FAULT=framebuffer_incomplete"
    STDERR "visaccess: error: the framebuffer is incomplete \\(status 0x8cd6\\)")
  reliability_test(gl.${backend}_query_begin_fails RC 1
    COMMAND $<TARGET_FILE:visaccess> analyze ${paper} --backend ${backend}
    ENV "${shim_env};VISACCESS_EGL_DEVICE=software;VISACCESS_GL_FAULT=query_begin_fails"
    STDERR "visaccess: error: OpenGL error GL_INVALID_OPERATION in occlusion query")
  reliability_test(gl.${backend}_query_read_fails RC 1
    COMMAND $<TARGET_FILE:visaccess> analyze ${paper} --backend ${backend}
    ENV "${shim_env};VISACCESS_EGL_DEVICE=software;VISACCESS_GL_FAULT=query_read_fails"
    STDERR "visaccess: error: OpenGL error GL_INVALID_OPERATION in occlusion query")
endforeach()
