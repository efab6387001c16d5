# The command line as a user meets it (label `cli`): exit codes and messages.
set(data ${CMAKE_CURRENT_SOURCE_DIR}/../data)
set(paper ${PROJECT_SOURCE_DIR}/scenes/paper_cereal_box.yaml)
set(out ${PROJECT_BINARY_DIR}/cli)

function(cli_test name)
  cmake_parse_arguments(T "" "RC;STDOUT;STDERR;ENV;CLEAN;TOUCH;GLOB;GLOB_COUNT;REQUIRES" "COMMAND" ${ARGN})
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
  add_test(NAME cli.${name} COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${command}" ${args} -P ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/run_cli.cmake)
  set_tests_properties(cli.${name} PROPERTIES LABELS cli)
  if(DEFINED T_REQUIRES)
    set_tests_properties(cli.${name} PROPERTIES FIXTURES_REQUIRED ${T_REQUIRES})
  endif()
endfunction()

cli_test(paper_answer RC 0
  COMMAND $<TARGET_FILE:visaccess> analyze ${paper} --json -
  STDOUT "\"result\": {\n    \"accessible\": true,\n    \"direction\": \"-y\",\n    \"sample_index\": 4"
  STDERR "accessible along -y at sample 4")
cli_test(bad_input_names_the_object_file RC 2
  COMMAND $<TARGET_FILE:visaccess> analyze ${data}/scenes/open_target_mesh.yaml
  STDERR "bad_open_mesh.yaml:5:3: error: mesh '[^']*open_cube.obj' must be closed and outward-wound, but it is not closed: open edge")
cli_test(missing_scene RC 2
  COMMAND $<TARGET_FILE:visaccess> analyze ${data}/no_such_scene.yaml
  STDERR "no_such_scene.yaml:1:1: error: file '[^']*' does not exist")
cli_test(unknown_option RC 2
  COMMAND $<TARGET_FILE:visaccess> analyze ${paper} --frobnicate
  STDERR "visaccess: error: unknown option '--frobnicate'")
cli_test(bad_resolution_override RC 2
  COMMAND $<TARGET_FILE:visaccess> analyze ${paper} --resolution 0.00001
  STDERR "limit is 8192")
cli_test(bad_counts_override RC 2
  COMMAND $<TARGET_FILE:visaccess> analyze ${paper} --counts quick
  STDERR "visaccess: error: --counts must be full or fast")
# Fast counts: the paper's blocked directions counted on the coarse grid, the same verdicts.
# Plain counting: the blocked objects proved on the CPU; conservative: the free direction's
# zeros from the coarse squares.
cli_test(fast_counts_mark_their_proved_counts RC 0
  COMMAND $<TARGET_FILE:visaccess> analyze ${paper} --counts fast --json -
  STDOUT "occluded_samples.: [1-9][0-9]*,[ \n]*.proved.: true,[ \n]*.retrievable.: false")
cli_test(fast_counts_mark_their_coarse_counts RC 0
  COMMAND $<TARGET_FILE:visaccess> analyze ${paper} --counts fast --conservative --json -
  STDOUT "occluded_samples.: 0,[ \n]*.coarse.: true,[ \n]*.retrievable.: true")
cli_test(fast_and_full_goldens_differ_in_counts_only RC 0
  COMMAND $<TARGET_FILE:visaccess> diff ${PROJECT_SOURCE_DIR}/golden/paper_cereal_box.json
          ${PROJECT_SOURCE_DIR}/golden/fast/paper_cereal_box.json --tolerance verdicts
  STDOUT "same \\(tolerance verdicts\\)")
cli_test(fast_counts_are_not_full_counts RC 1
  COMMAND $<TARGET_FILE:visaccess> diff ${PROJECT_SOURCE_DIR}/golden/paper_cereal_box.json
          ${PROJECT_SOURCE_DIR}/golden/fast/paper_cereal_box.json
  STDOUT "directions\\[\"-x\"\\]\\.object\\.occluded_samples: expected 84000, got [0-9]+ \\(differs by")
cli_test(help RC 0 COMMAND $<TARGET_FILE:visaccess> analyze --help STDOUT "Usage: visaccess analyze \\[OPTIONS\\] SCENE\\.\\.\\.")
cli_test(no_gl_context_exits_3 RC 3
  COMMAND $<TARGET_FILE:visaccess> analyze ${paper} --backend egl
  ENV "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent/egl_vendor.json"
  STDERR "no GL context: egl: ")
cli_test(check_passes_on_the_paper RC 0
  COMMAND $<TARGET_FILE:visaccess> check ${paper} --resolution 0.002
  STDOUT "paper_cereal_box: all expectations met")
# In far mode the paper's +y is never reached, so its expectation (not retrievable) is unmet.
cli_test(unmet_expectation_fails_check RC 1
  COMMAND $<TARGET_FILE:visaccess> check ${paper} --mode far --resolution 0.002
  STDOUT "FAIL  retrievable\\[\\+y\\]: expected false, got \\(absent\\)")
cli_test(pictures_of_every_query RC 0
  COMMAND $<TARGET_FILE:visaccess> analyze ${paper} --images ${out}/pictures
  CLEAN ${out}/pictures TOUCH ${out}/pictures/q99_-z_object.png GLOB ${out}/pictures/q*.png GLOB_COUNT 13
  STDOUT "wrote 13 query pictures")
add_test(NAME cli.broken_golden_fails_with_a_readable_diff
  COMMAND ${CMAKE_COMMAND} -DVISACCESS=$<TARGET_FILE:visaccess> -DGOLDEN=${PROJECT_SOURCE_DIR}/golden/paper_cereal_box.json
          -DRESULT=${PROJECT_BINARY_DIR}/results/osmesa/paper_cereal_box.json -DOUT=${out}/broken_golden.json
          -P ${CMAKE_CURRENT_SOURCE_DIR}/broken_golden.cmake)
set_tests_properties(cli.broken_golden_fails_with_a_readable_diff PROPERTIES
  LABELS cli FIXTURES_REQUIRED results.osmesa)
cli_test(missing_golden_says_how_to_bless RC 1
  COMMAND $<TARGET_FILE:visaccess> diff ${data}/no_such_golden.json ${PROJECT_BINARY_DIR}/results/osmesa/paper_cereal_box.json
  REQUIRES results.osmesa
  STDERR "scripts/bless no_such_golden")
# A result is read by its type (analysis/result_json.hpp): thin_obstacle's golden with one key
# misspelt ("occluded_sample") is bad input naming the member, not a difference to report.
cli_test(diff_refuses_a_result_with_a_misspelt_member RC 2
  COMMAND $<TARGET_FILE:visaccess> diff ${PROJECT_SOURCE_DIR}/golden/thin_obstacle.json ${data}/results/thin_obstacle_misspelt.json
  STDERR "visaccess: error: '[^']*thin_obstacle_misspelt.json' is not a visaccess/result-1 result: its 'directions\\[0\\]\\.object\\.occluded_sample' is not a member of a visaccess/result-1 result")
cli_test(compare_agrees_on_the_paper RC 0
  COMMAND $<TARGET_FILE:visaccess> compare ${paper} --resolution 0.001
  STDOUT "paper_cereal_box: 13 queries, all agree")
# With fast counts too every query reaches both oracles: none is left to the free-space proof.
cli_test(compare_asks_both_oracles_with_fast_counts RC 0
  COMMAND $<TARGET_FILE:visaccess> compare ${paper} --counts fast
  STDOUT "paper_cereal_box: 14 queries, all agree")
# Silhouette edges exactly on pixel centres: GL's fill rule and the ray caster differ by
# one column (600 against 630); compare must say so, picture it, and fail.
cli_test(compare_pictures_a_disagreement RC 1
  COMMAND $<TARGET_FILE:visaccess> compare ${data}/scenes/edges_on_pixel_centres.yaml --images ${out}/disagreement
  CLEAN ${out}/disagreement GLOB ${out}/disagreement/q00_-z_object_diff.png GLOB_COUNT 1
  STDOUT "q00   -z         object        -        600        630      \\+30         7  COUNTS DIFFER -> ")
cli_test(tiny_resolution_is_refused RC 2
  COMMAND $<TARGET_FILE:visaccess> analyze ${paper} --resolution 1e-12
  STDERR "visaccess: error: --resolution 1e-12: resolution 1e-12 m over this workspace needs up to [0-9.e+]+ pixels per edge; the limit is 8192")
cli_test(check_refuses_another_scenes_result RC 2
  COMMAND $<TARGET_FILE:visaccess> check ${PROJECT_SOURCE_DIR}/scenes/rotated_paper_cereal_box.yaml --result ${PROJECT_BINARY_DIR}/results/osmesa/paper_cereal_box.json
  REQUIRES results.osmesa
  STDERR "is not a result of [^ ]*rotated_paper_cereal_box.yaml with these settings \\(its 'scene' is \"paper_cereal_box\"")
if(VISACCESS_BENCHES)
  cli_test(bench_reports_a_disagreement_without_timings RC 1
    COMMAND $<TARGET_FILE:visaccess-bench> --repeat 1 ${data}/scenes/edges_on_pixel_centres.yaml
    STDOUT "GL and ray-cast answers differ \\(run -1\\), no timings reported")
endif()

# --grasp FILE|- (analysis/grasp_output.hpp): the chosen access as a moveit_msgs/Grasp in YAML;
# nothing accessible is `accessible: false`, exit 0; what cannot be written is refused first.
cli_test(grasp_of_the_paper_to_stdout RC 0
  COMMAND $<TARGET_FILE:visaccess> analyze ${paper} --oracle raycast --resolution 0.002 --grasp -
  STDOUT "\nid: \"paper_cereal_box/cereal_box/-y/4\"\ngrasp_pose:\n  header:\n    frame_id: world\n  pose:\n    position: {x: 0.0, y: 0.0, z: 0.3}\n    orientation: {x: 0.707106781, y: -0.707106781, z: 0.0, w: 0.0}\ngrasp_quality: 1.0\npre_grasp_approach:\n  direction:\n    header:\n      frame_id: world\n    vector: {x: 0.0, y: 0.0, z: -1.0}\n  desired_distance: 0.25\n  min_distance: 0.06\n"
  STDERR "accessible along -y at sample 4")
cli_test(grasp_of_nothing_accessible_is_accessible_false RC 0
  COMMAND $<TARGET_FILE:visaccess> analyze ${PROJECT_SOURCE_DIR}/scenes/panda_box_fingers_past_ledges.yaml --oracle raycast --grasp -
  STDOUT "\naccessible: false\n$" STDERR "not accessible along any direction")
cli_test(grasp_and_json_both_to_stdout_are_refused RC 2
  COMMAND $<TARGET_FILE:visaccess> analyze ${paper} --json - --grasp -
  STDERR "visaccess: error: --json - and --grasp - would both write to stdout: name a file for one of them")
cli_test(grasp_of_two_scenes_is_refused RC 2
  COMMAND $<TARGET_FILE:visaccess> analyze ${paper} ${paper} --grasp grasp.yaml
  STDERR "visaccess: error: --grasp names one file, for one scene; it was given 2 scenes")
cli_test(grasp_to_a_folder_is_refused RC 2
  COMMAND $<TARGET_FILE:visaccess> analyze ${paper} --grasp ${PROJECT_SOURCE_DIR}/scenes
  STDERR "visaccess: error: --grasp [^ ]*scenes: it is a folder; name a file to write the grasp to")

# Priorities on the fly (paper IV): --priority overrides the stored ones and the scene's, and
# changes the chosen access ("+x" in the scene as stored, "-x" lifted above it here).
set(ties ${PROJECT_SOURCE_DIR}/scenes/priority_ties_file_order.yaml)
cli_test(priority_option_changes_the_choice RC 0
  COMMAND $<TARGET_FILE:visaccess> analyze ${ties} --priority -x=5 --json -
  STDOUT "\"result\": {\n    \"accessible\": true,\n    \"direction\": \"-x\""
  STDERR "  -x                5  yes")
# Over the scene's own analysis.priorities ("-z" 3 there, "-x" 2): "+x" at 4 comes first, so
# the fixture's expectation ("-z") is unmet.
cli_test(priority_option_overrides_the_scene RC 1
  COMMAND $<TARGET_FILE:visaccess> check ${PROJECT_SOURCE_DIR}/scenes/priorities_reorder.yaml --priority +x=4
  STDOUT "FAIL  result.direction: expected \"-z\", got \"\\+x\"")
cli_test(priority_option_names_an_unknown_access RC 2
  COMMAND $<TARGET_FILE:visaccess> analyze ${ties} --priority top=1
  STDERR "visaccess: error: --priority top=1: the target 'block' has no access 'top'")
cli_test(priority_option_needs_a_number RC 2
  COMMAND $<TARGET_FILE:visaccess> analyze ${ties} --priority -x=high
  STDERR "--priority -x=high: expected NAME=P with P a finite number")
cli_test(scene_priorities_name_an_unknown_access RC 2
  COMMAND $<TARGET_FILE:visaccess> analyze ${data}/scenes/unknown_priority_name.yaml
  STDERR "unknown_priority_name.yaml:9:5: error: priorities names access 'top', which the target 'box' has not")
cli_test(one_point_curve_takes_one_sample RC 2
  COMMAND $<TARGET_FILE:visaccess> analyze ${data}/scenes/point_curve_samples.yaml
  STDERR "bad_point_samples.yaml:12:7: error: a contact curve of one point is a single contact point: its samples must be 1")

# Conservative mode from the command line: the rod that pixel centres miss blocks the lift,
# so the plain scene's own expectation (accessible) fails; and the loader says what the
# mode blocks, at the key, when the scene asks for it.
set(thin_rod ${PROJECT_SOURCE_DIR}/scenes/thin_rod_subpixel.yaml)
cli_test(conservative_flag_sees_the_subpixel_rod RC 1
  COMMAND $<TARGET_FILE:visaccess> check ${thin_rod} --conservative
  STDOUT "FAIL  result.accessible: expected true, got false")
cli_test(conservative_key_warns_at_its_position RC 0
  COMMAND $<TARGET_FILE:visaccess> analyze ${PROJECT_SOURCE_DIR}/scenes/thin_rod_subpixel_conservative.yaml
  STDERR "thin_rod_subpixel_conservative.yaml:15:3: warning: conservative: side_tolerance 0.0005 m is not above a pixel's diagonal \\(0.00142526 m\\)")
cli_test(compare_exact_names_the_false_accepts RC 1
  COMMAND $<TARGET_FILE:visaccess> compare ${thin_rod} --exact
  STDOUT "FALSE ACCEPT  gl plain q00 -z object: 0 samples; exact: meets obstacles\\[0\\] 150 mm in front of a back face")
# visaccess hands compare --exact to visaccess-exact beside it; without it, it says so.
cli_test(compare_exact_names_its_missing_checker RC 1
  COMMAND sh -c "rm -rf ${out}/alone && mkdir -p ${out}/alone && cp $<TARGET_FILE:visaccess> ${out}/alone/ && exec ${out}/alone/visaccess compare ${paper} --exact"
  STDERR "compare --exact runs [^ ]*/alone/visaccess-exact \\(visaccess with the exact checker\\): No such file or directory")
cli_test(compare_exact_refuses_images RC 2
  COMMAND $<TARGET_FILE:visaccess> compare ${thin_rod} --exact --images ${out}/exact_images
  STDERR "--images and --exact do not go together")

# Many scenes in one process (analyze SCENE...): one result per scene in --json-dir, and a
# scene with bad input reported while the others still run (exit 2 at the end).
cli_test(analyze_many_scenes_in_one_process RC 0
  COMMAND $<TARGET_FILE:visaccess> analyze ${paper} ${PROJECT_SOURCE_DIR}/scenes/priority_ties_file_order.yaml --json-dir ${out}/batch --strip
  CLEAN ${out}/batch GLOB ${out}/batch/*.json GLOB_COUNT 2
  STDOUT "analysed 2 scenes, 0 with errors")
cli_test(analyze_batch_goes_on_past_bad_input RC 2
  COMMAND $<TARGET_FILE:visaccess> analyze ${data}/scenes/point_curve_samples.yaml ${paper} --oracle raycast
  STDERR "bad_point_samples.yaml:12:7: error: a contact curve of one point"
  STDOUT "accessible along -y at sample 4.*analysed 2 scenes, 1 with errors")
cli_test(analyze_json_takes_one_scene RC 2
  COMMAND $<TARGET_FILE:visaccess> analyze ${paper} ${paper} --json ${out}/two.json
  STDERR "visaccess: error: --json names one file, for one scene; with 2 scenes use --json-dir DIR")
cli_test(help_of_a_command RC 0 COMMAND $<TARGET_FILE:visaccess> help diff
  STDOUT "Usage: visaccess diff \\[OPTIONS\\] RESULTS")

# convert-cloud: PCL's compressed milk.pcd to binary, that to binary_compressed, and back to
# binary: the two binary files are the same bytes (the same points and viewpoint).
set(milk ${data}/real/milk.pcd)
set(convert_dir ${out}/convert)
cli_test(convert_cloud_round_trips_a_compressed_pcd RC 0
  COMMAND sh -c "rm -rf ${convert_dir} && mkdir -p ${convert_dir} && cd ${convert_dir} && \
$<TARGET_FILE:visaccess> convert-cloud ${milk} binary.pcd && \
$<TARGET_FILE:visaccess> convert-cloud binary.pcd compressed.pcd --data binary_compressed && \
$<TARGET_FILE:visaccess> convert-cloud compressed.pcd again.pcd && cmp binary.pcd again.pcd"
  STDOUT "milk.pcd: 13704 points; wrote binary.pcd \\(PCD binary\\)\nbinary.pcd: 13704 points; wrote compressed.pcd \\(PCD binary_compressed\\)\ncompressed.pcd: 13704 points; wrote again.pcd \\(PCD binary\\)\n$")
cli_test(convert_cloud_data_only_for_a_pcd RC 2
  COMMAND $<TARGET_FILE:visaccess> convert-cloud ${milk} ${out}/milk.ply --data ascii
  STDERR "visaccess: error: --data is for a .pcd OUT, not '[^']*milk.ply'")
cli_test(convert_cloud_unknown_output_format RC 2
  COMMAND $<TARGET_FILE:visaccess> convert-cloud ${milk} ${out}/milk.obj
  STDERR "visaccess: error: convert-cloud writes .pcd, .ply or .xyz, not '[^']*milk.obj'")
# milk.pcd cut to 1000 bytes: its 88836-byte stream starts at byte offset 191.
cli_test(convert_cloud_truncated_input_names_the_byte_offset RC 2
  COMMAND sh -c "mkdir -p ${out} && head -c 1000 ${milk} > ${out}/truncated_milk.pcd && \
exec $<TARGET_FILE:visaccess> convert-cloud ${out}/truncated_milk.pcd ${out}/never.pcd"
  STDERR "truncated_milk.pcd:0:0: error: truncated: the compressed size at byte offset 183 is 88836 bytes, but the file has 809 bytes from byte offset 191")

# visaccess render and capture (issue 24): CLI11 help like every command, clear refusals,
# and the pictures they write (their content is checked by unit.test_scene_picture).
cli_test(render_help RC 0 COMMAND $<TARGET_FILE:visaccess> render --help
  STDOUT "Usage: visaccess render \\[OPTIONS\\] SCENE.*--camera X,Y,Z.*--look-at X,Y,Z.*--result FILE")
cli_test(capture_help_is_cli11_s RC 0 COMMAND $<TARGET_FILE:visaccess> capture --help
  STDOUT "Usage: visaccess capture \\[OPTIONS\\] SCENE.*--camera POSE REQUIRED.*--look-at X,Y,Z.*--max-range M")
cli_test(help_of_capture RC 0 COMMAND $<TARGET_FILE:visaccess> help capture STDOUT "Usage: visaccess capture \\[OPTIONS\\] SCENE")
cli_test(capture_needs_a_camera RC 2 COMMAND $<TARGET_FILE:visaccess> capture ${paper} --out x.ply
  STDERR "visaccess: error: capture needs --camera POSE \\(try --help\\)")
cli_test(capture_refuses_an_unknown_option RC 2 COMMAND $<TARGET_FILE:visaccess> capture ${paper} --camera 1,1,1 --out x.ply --zoom 2
  STDERR "visaccess: error: unknown option '--zoom' for capture")
cli_test(capture_checks_its_width RC 2 COMMAND $<TARGET_FILE:visaccess> capture ${paper} --camera 1,1,1 --look-at 0,0,0 --out ${out}/c.ply --width 0
  STDERR "--width must be a whole number from 1 to 8192")
cli_test(render_needs_out RC 2 COMMAND $<TARGET_FILE:visaccess> render ${paper}
  STDERR "visaccess: error: render needs --out FILE.png")
cli_test(render_writes_png_only RC 2 COMMAND $<TARGET_FILE:visaccess> render ${paper} --out ${out}/scene.jpg
  STDERR "--out writes a PNG: name a .png file")
cli_test(render_camera_is_three_numbers RC 2 COMMAND $<TARGET_FILE:visaccess> render ${paper} --out ${out}/s.png --camera 1,2
  STDERR "--camera expects X,Y,Z")
cli_test(render_camera_not_on_its_target RC 2
  COMMAND $<TARGET_FILE:visaccess> render ${paper} --out ${out}/s.png --camera 0,0,0.28 --look-at 0,0,0.28
  STDERR "--camera and --look-at are the same point")
cli_test(render_size_in_range RC 2 COMMAND $<TARGET_FILE:visaccess> render ${paper} --out ${out}/s.png --width 8
  STDERR "--width and --height must be from 16 to 4096 pixels")
cli_test(render_result_of_another_scene RC 2
  COMMAND $<TARGET_FILE:visaccess> render ${PROJECT_SOURCE_DIR}/scenes/thin_obstacle.yaml --out ${out}/s.png
          --result ${PROJECT_SOURCE_DIR}/golden/paper_cereal_box.json
  STDERR "is of scene 'paper_cereal_box', target 'cereal_box', not of 'thin_obstacle'")
cli_test(render_bad_scene_names_its_line RC 2
  COMMAND $<TARGET_FILE:visaccess> render ${data}/scenes/open_target_mesh.yaml --out ${out}/s.png
  STDERR "bad_open_mesh.yaml:5:3: error: mesh")
cli_test(render_a_golden_s_answer RC 0
  COMMAND $<TARGET_FILE:visaccess> render ${paper} --out ${out}/paper_scene.png --width 320 --height 240
          --result ${PROJECT_SOURCE_DIR}/golden/paper_cereal_box.json
  STDOUT "paper_cereal_box \\| target cereal_box \\| accessible along -y \\(sample 4\\)\n.*wrote [^\n]*paper_scene.png \\(320 x [0-9]+\\)")
cli_test(render_on_the_ray_caster RC 0
  COMMAND $<TARGET_FILE:visaccess> render ${paper} --oracle raycast --analyze --out ${out}/paper_rays.png --width 200 --height 150
  STDOUT "accessible along -y \\(sample 4\\)\n.*drawn by Embree ray caster")

# export-moveit: the paper's world as a MoveIt .scene (its ids and counts in the summary and
# the file's first object line), and the usage errors.
cli_test(export_moveit_writes_the_paper RC 0
  COMMAND $<TARGET_FILE:visaccess> export-moveit ${paper} --out ${out}/moveit/paper.scene
  STDOUT "wrote [^\n]*paper.scene: 1 object\\(s\\), 1 plane\\(s\\), 2 obstacle\\(s\\), 0 octree cell\\(s\\)")
cli_test(export_moveit_needs_a_scene_file_name RC 2
  COMMAND $<TARGET_FILE:visaccess> export-moveit ${paper} --out ${out}/moveit/paper.txt
  STDERR "visaccess: error: --out writes a MoveIt .scene file: name a .scene file, got '[^']*paper.txt'")
cli_test(export_moveit_needs_out RC 2
  COMMAND $<TARGET_FILE:visaccess> export-moveit ${paper}
  STDERR "visaccess: error: export-moveit needs --out FILE.scene")
# Every command's help is CLI11's, generated from its options (issue 24: capture's was hand-written).
foreach(command octree convert-cloud export-moveit)
  cli_test(help_${command}_is_cli11_s RC 0 COMMAND $<TARGET_FILE:visaccess> ${command} --help STDOUT "Usage: visaccess ${command} \\[OPTIONS\\]")
endforeach()
cli_test(octree_needs_out RC 2 COMMAND $<TARGET_FILE:visaccess> octree ${paper}
  STDERR "visaccess: error: octree needs --out FILE.ply")
cli_test(convert_cloud_needs_two_files RC 2 COMMAND $<TARGET_FILE:visaccess> convert-cloud ${data}/real/milk.pcd
  STDERR "visaccess: error: convert-cloud needs IN and OUT files")
# visaccess map (README, Accessibility maps): bad options exit 2 with their message; the
# well's upper hemisphere of 40 lattice directions plus straight down, as JSON.
cli_test(map_bad_direction_count RC 2
  COMMAND $<TARGET_FILE:visaccess> map ${paper} --directions 0
  STDERR "--directions must be a whole number from 1 to 1000000, got '0'")
cli_test(map_bad_picture_name RC 2
  COMMAND $<TARGET_FILE:visaccess> map ${paper} --out map.jpg
  STDERR "--out map.jpg: the picture must be a .png or .svg file")
cli_test(map_bad_direction RC 2
  COMMAND $<TARGET_FILE:visaccess> map ${paper} --direction 1,2
  STDERR "--direction 1,2: expected X,Y,Z")
cli_test(map_json_of_the_well RC 0
  COMMAND $<TARGET_FILE:visaccess> map ${PROJECT_SOURCE_DIR}/scenes/map_box_in_well.yaml --directions 40 --hemisphere
          --direction 0,0,-1 --json - --strip
  STDOUT "\"free_fraction\": 0.095238,\n \"access\": \\[\n  {\n   \"name\": \"-z\",\n   \"direction\": \\[\n    0.0,\n    0.0,\n    -1.0\n   \\],\n   \"retrievable\": true,\n   \"occluded_samples\": 0,\n   \"nearest\": 20,\n   \"nearest_angle_deg\": 0.0,\n   \"agrees\": true")
cli_test(help_map_is_cli11_s RC 0 COMMAND $<TARGET_FILE:visaccess> map --help
  STDOUT "Usage: visaccess map \\[OPTIONS\\] SCENE.*--directions N.*--hemisphere.*--direction X,Y,Z.*--exact")
cli_test(map_refuses_an_unknown_option RC 2 COMMAND $<TARGET_FILE:visaccess> map ${paper} --zoom 2
  STDERR "visaccess: error: unknown option '--zoom' for map")
