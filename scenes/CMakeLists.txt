# Every fixture scene (scenes/*.yaml) is analysed once per variant, all fixtures of a variant
# in one process (one GL context for all: on llvmpipe its creation and shader compilation
# cost more than a small scene's analysis), into results/VARIANT/F.json (ctest fixtures
# results.VARIANT; label analysis):
#   osmesa   the main analysis; it also leaves a picture of every query in results/pictures/F/
#   egl      the EGL context on the same rasterizer (llvmpipe, even where a GPU is present)
#   lp2      OSMesa with LP_NUM_THREADS=2: llvmpipe's own two threads rasterize (the default,
#            LP_NUM_THREADS unset, is 0: the drawing thread does; gl_context.hpp)
#   fast     fast counts (analysis.counts: fast), on GL (fast/gl) and on the ray caster (fast/raycast)
# and then, per fixture F:
#   fixture.F         its expect: block holds                                    (label fixture)
#   golden.F          the result matches golden/F.json: exactly where the result's renderer is
#                     the one that blessed the goldens (golden/renderer.txt), else within the
#                     golden tolerance                                           (label golden)
#   backends.F        OSMesa and EGL give identical counts                       (label agreement)
#   threads.F         LP_NUM_THREADS=2 gives identical counts                    (label agreement)
#   agreement.F       GL and the Embree ray caster agree query by query          (label agreement)
#   fast.F            fast counts give the verdicts of the full counts           (label fast)
#   golden_fast.F     the fast result matches golden/fast/F.json                 (label golden)
#   agreement_fast.F  GL and the ray caster agree, fast counts on both           (label agreement)
#   map_agreement.F   GL and the ray caster give the same verdicts over a 32-direction
#                     accessibility map, fast counts without the CPU proof
#                     (engine/tests/test_map_agreement.cpp)                       (label map)
file(GLOB visaccess_fixtures CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.yaml)
set(results ${PROJECT_BINARY_DIR}/results)
set(golden ${PROJECT_SOURCE_DIR}/golden)
file(MAKE_DIRECTORY ${results})

# visaccess_analysis(VARIANT [ANALYZE OPTION...]): every fixture into results/VARIANT/.
function(visaccess_analysis variant)
  add_test(NAME analyze.${variant}
           COMMAND visaccess analyze ${CMAKE_CURRENT_SOURCE_DIR} --json-dir ${results}/${variant} ${ARGN})
  string(REPLACE "/" "." name ${variant})
  set_tests_properties(analyze.${variant} PROPERTIES FIXTURES_SETUP results.${name} LABELS analysis TIMEOUT 600)
endfunction()
visaccess_analysis(osmesa --backend osmesa --images ${results}/pictures)
visaccess_analysis(egl --backend egl)
set_tests_properties(analyze.egl PROPERTIES ENVIRONMENT VISACCESS_EGL_DEVICE=software)
visaccess_analysis(lp2 --backend osmesa)
set_tests_properties(analyze.lp2 PROPERTIES ENVIRONMENT LP_NUM_THREADS=2)
visaccess_analysis(fast/gl --counts fast --backend osmesa)
visaccess_analysis(fast/raycast --counts fast --oracle raycast)

foreach(scene ${visaccess_fixtures})
  get_filename_component(fixture ${scene} NAME_WE)
  set(main_result ${results}/osmesa/${fixture}.json)
  set(fast_result ${results}/fast/gl/${fixture}.json)

  add_test(NAME fixture.${fixture} COMMAND visaccess check ${scene} --result ${main_result})
  set_tests_properties(fixture.${fixture} PROPERTIES FIXTURES_REQUIRED results.osmesa LABELS fixture)

  add_test(NAME golden.${fixture} COMMAND visaccess diff ${golden}/${fixture}.json ${main_result} --exact-on ${golden}/renderer.txt)
  set_tests_properties(golden.${fixture} PROPERTIES FIXTURES_REQUIRED results.osmesa LABELS golden)

  add_test(NAME backends.${fixture}
           COMMAND visaccess diff ${main_result} ${results}/egl/${fixture}.json --tolerance exact)
  set_tests_properties(backends.${fixture} PROPERTIES FIXTURES_REQUIRED "results.osmesa;results.egl" LABELS agreement)

  add_test(NAME threads.${fixture}
           COMMAND visaccess diff ${main_result} ${results}/lp2/${fixture}.json --tolerance exact)
  set_tests_properties(threads.${fixture} PROPERTIES FIXTURES_REQUIRED "results.osmesa;results.lp2" LABELS agreement)

  add_test(NAME agreement.${fixture}
           COMMAND visaccess compare ${scene} --images ${results}/compare/${fixture})
  set_tests_properties(agreement.${fixture} PROPERTIES LABELS agreement)

  add_test(NAME fast.${fixture} COMMAND visaccess diff ${main_result} ${fast_result} --tolerance verdicts)
  set_tests_properties(fast.${fixture} PROPERTIES FIXTURES_REQUIRED "results.osmesa;results.fast.gl" LABELS fast)

  add_test(NAME golden_fast.${fixture} COMMAND visaccess diff ${golden}/fast/${fixture}.json ${fast_result} --exact-on ${golden}/renderer.txt)
  set_tests_properties(golden_fast.${fixture} PROPERTIES FIXTURES_REQUIRED results.fast.gl LABELS golden)

  add_test(NAME agreement_fast.${fixture}
           COMMAND visaccess diff ${fast_result} ${results}/fast/raycast/${fixture}.json --tolerance agreement)
  set_tests_properties(agreement_fast.${fixture} PROPERTIES
    FIXTURES_REQUIRED "results.fast.gl;results.fast.raycast" LABELS agreement)

  add_test(NAME map_agreement.${fixture} COMMAND test_map_agreement ${scene} 32)
  set_tests_properties(map_agreement.${fixture} PROPERTIES LABELS map SKIP_RETURN_CODE 77)
endforeach()

# The plain mode's miss in a map: along one of 200 directions the ray caster meets the
# 0.3-pixel rod at 66 pixel centres and GL at none (sub-pixel geometry: README, Known
# limits); the map agreement must find it.
add_test(NAME map_agreement.thin_rod_subpixel_200 COMMAND test_map_agreement ${CMAKE_CURRENT_SOURCE_DIR}/thin_rod_subpixel.yaml 200 full)
set_tests_properties(map_agreement.thin_rod_subpixel_200 PROPERTIES LABELS map
  PASS_REGULAR_EXPRESSION "direction 194 \\([^)]*\\): gl 0, raycast 66 .*1 verdict\\(s\\) differ beyond the tolerance")

# A map's directions against the exact geometry (label exact): `visaccess map --exact` in
# conservative mode, 60 directions; a false accept fails.
foreach(fixture paper_cereal_box map_box_on_plane map_box_in_well touching_wall_conservative real_mug captured_shelf)
  add_test(NAME exact_map.${fixture}
           COMMAND visaccess map ${CMAKE_CURRENT_SOURCE_DIR}/${fixture}.yaml --conservative --exact --directions 60)
  set_tests_properties(exact_map.${fixture} PROPERTIES LABELS exact
    PASS_REGULAR_EXPRESSION "exact \\(FCL\\) over 60 directions in [0-9.]+ ms: 0 false accept\\(s\\)")
endforeach()

# compare --exact (label exact): every query of both oracles, plain and conservative, against
# the exact geometry; a false accept in the scene's own mode fails.
foreach(fixture thin_rod_subpixel_conservative touching_wall_conservative resting_lift_conservative paper_cereal_box
                touching_wall_side_tolerance slide_tilted_table slide_tilted_table_conservative finger_past_walls
                finger_past_walls_conservative real_milk_carton real_mug real_cracker_box captured_shelf
                captured_clutter captured_open_box moveit_table_objects moveit_shelf moveit_old_format
                panda_paper_cereal_box panda_fingers_past_ledges panda_box_fingers_past_ledges
                map_box_on_plane map_box_in_well)
  add_test(NAME exact.${fixture} COMMAND visaccess compare ${CMAKE_CURRENT_SOURCE_DIR}/${fixture}.yaml --exact)
  set_tests_properties(exact.${fixture} PROPERTIES LABELS exact)
endforeach()
# The plain mode's miss, pinned: both oracles call the block and the gripper free past a
# 0.3-pixel rod, four false accepts, which compare --exact must find.
add_test(NAME exact.thin_rod_subpixel COMMAND visaccess compare ${CMAKE_CURRENT_SOURCE_DIR}/thin_rod_subpixel.yaml --exact)
set_tests_properties(exact.thin_rod_subpixel PROPERTIES LABELS exact
  PASS_REGULAR_EXPRESSION "thin_rod_subpixel: 4 false accept\\(s\\) in its own mode \\(plain\\)")

# Scene pictures (visaccess render, label picture): the same PNG bytes whatever
# LP_NUM_THREADS, and analyze --images' scene.png is visaccess render's picture of the same
# result, byte for byte (their content: unit.test_scene_picture).
set(pictures ${results}/scene_pictures)
file(MAKE_DIRECTORY ${pictures})
foreach(fixture paper_cereal_box captured_shelf real_milk_carton)
  set(scene ${CMAKE_CURRENT_SOURCE_DIR}/${fixture}.yaml)
  foreach(threads default 2)
    add_test(NAME render.${fixture}.lp_${threads}
             COMMAND visaccess render ${scene} --result ${results}/osmesa/${fixture}.json --backend osmesa
                     --out ${pictures}/${fixture}_lp_${threads}.png)
    set_tests_properties(render.${fixture}.lp_${threads} PROPERTIES FIXTURES_REQUIRED results.osmesa
                         FIXTURES_SETUP picture.${fixture} LABELS picture)
  endforeach()
  set_tests_properties(render.${fixture}.lp_2 PROPERTIES ENVIRONMENT LP_NUM_THREADS=2)
  add_test(NAME picture.${fixture}.threads
           COMMAND ${CMAKE_COMMAND} -E compare_files ${pictures}/${fixture}_lp_default.png ${pictures}/${fixture}_lp_2.png)
  add_test(NAME picture.${fixture}.analyze_images
           COMMAND ${CMAKE_COMMAND} -E compare_files ${pictures}/${fixture}_lp_default.png ${results}/pictures/${fixture}/scene.png)
  set_tests_properties(picture.${fixture}.threads picture.${fixture}.analyze_images PROPERTIES
                       FIXTURES_REQUIRED "picture.${fixture};results.osmesa" LABELS picture)
endforeach()
