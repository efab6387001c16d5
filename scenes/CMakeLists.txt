# Per fixture scene (scenes/*.yaml), each analysis computed once (ctest fixtures) and then:
#   fixture.F    its expect: block holds                          (label fixture)
#   golden.F     the result matches golden/F.json                 (label golden)
#   backends.F   OSMesa and EGL give identical counts             (label agreement)
#   threads.F    LP_NUM_THREADS=1 gives identical counts           (label agreement)
#   agreement.F  GL and the Embree ray caster agree query by query (label agreement)
# and with fast counts (analysis.counts: fast), every fixture analysed in one process per oracle:
#   fast.F            the same verdicts as the full counts of analyze.F.osmesa (label fast)
#   golden_fast.F     the result matches golden/fast/F.json                (label golden)
#   agreement_fast.F  GL and the ray caster agree, fast counts on both      (label agreement)
file(GLOB visaccess_fixtures CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.yaml)
set(results ${PROJECT_BINARY_DIR}/results)
set(golden ${PROJECT_SOURCE_DIR}/golden)
file(MAKE_DIRECTORY ${results})

function(visaccess_analysis fixture scene variant)
  add_test(NAME analyze.${fixture}.${variant}
           COMMAND visaccess analyze ${scene} --json ${results}/${fixture}.${variant}.json ${ARGN})
  set_tests_properties(analyze.${fixture}.${variant} PROPERTIES
    FIXTURES_SETUP ${fixture}.${variant} LABELS analysis)
endfunction()

set(fast ${results}/fast)
add_test(NAME analyze.fast.gl COMMAND visaccess analyze ${CMAKE_CURRENT_SOURCE_DIR} --counts fast --backend osmesa
                                       --strip --json-dir ${fast}/gl)
add_test(NAME analyze.fast.raycast COMMAND visaccess analyze ${CMAKE_CURRENT_SOURCE_DIR} --counts fast --oracle raycast
                                            --strip --json-dir ${fast}/raycast)
foreach(oracle gl raycast)
  set_tests_properties(analyze.fast.${oracle} PROPERTIES FIXTURES_SETUP fast.${oracle} LABELS analysis)
endforeach()

foreach(scene ${visaccess_fixtures})
  get_filename_component(fixture ${scene} NAME_WE)
  # The main analysis also leaves a picture of every query it made: what was tested, visible.
  visaccess_analysis(${fixture} ${scene} osmesa --backend osmesa --images ${results}/pictures/${fixture})
  visaccess_analysis(${fixture} ${scene} egl --backend egl)
  # The same rasterizer as OSMesa's (llvmpipe), even where a GPU is present: compared exactly.
  set_tests_properties(analyze.${fixture}.egl PROPERTIES ENVIRONMENT VISACCESS_EGL_DEVICE=software)
  visaccess_analysis(${fixture} ${scene} lp1 --backend osmesa)
  set_tests_properties(analyze.${fixture}.lp1 PROPERTIES ENVIRONMENT LP_NUM_THREADS=1)
  set(main_result ${results}/${fixture}.osmesa.json)

  add_test(NAME fixture.${fixture} COMMAND visaccess check ${scene} --result ${main_result})
  set_tests_properties(fixture.${fixture} PROPERTIES FIXTURES_REQUIRED ${fixture}.osmesa LABELS fixture)

  add_test(NAME golden.${fixture} COMMAND visaccess diff ${golden}/${fixture}.json ${main_result})
  set_tests_properties(golden.${fixture} PROPERTIES FIXTURES_REQUIRED ${fixture}.osmesa LABELS golden)

  add_test(NAME backends.${fixture}
           COMMAND visaccess diff ${main_result} ${results}/${fixture}.egl.json --tolerance exact)
  set_tests_properties(backends.${fixture} PROPERTIES
    FIXTURES_REQUIRED "${fixture}.osmesa;${fixture}.egl" LABELS agreement)

  add_test(NAME threads.${fixture}
           COMMAND visaccess diff ${main_result} ${results}/${fixture}.lp1.json --tolerance exact)
  set_tests_properties(threads.${fixture} PROPERTIES
    FIXTURES_REQUIRED "${fixture}.osmesa;${fixture}.lp1" LABELS agreement)

  add_test(NAME agreement.${fixture}
           COMMAND visaccess compare ${scene} --images ${results}/compare/${fixture})
  set_tests_properties(agreement.${fixture} PROPERTIES LABELS agreement)

  add_test(NAME fast.${fixture} COMMAND visaccess diff ${main_result} ${fast}/gl/${fixture}.json --tolerance verdicts)
  set_tests_properties(fast.${fixture} PROPERTIES FIXTURES_REQUIRED "${fixture}.osmesa;fast.gl" LABELS fast)

  add_test(NAME golden_fast.${fixture} COMMAND visaccess diff ${golden}/fast/${fixture}.json ${fast}/gl/${fixture}.json)
  set_tests_properties(golden_fast.${fixture} PROPERTIES FIXTURES_REQUIRED fast.gl LABELS golden)

  add_test(NAME agreement_fast.${fixture}
           COMMAND visaccess diff ${fast}/gl/${fixture}.json ${fast}/raycast/${fixture}.json --tolerance agreement)
  set_tests_properties(agreement_fast.${fixture} PROPERTIES FIXTURES_REQUIRED "fast.gl;fast.raycast" LABELS agreement)
endforeach()

# compare --exact (label exact): every query of both oracles, plain and conservative, against
# the exact geometry; a false accept in the scene's own mode fails.
foreach(fixture thin_rod_subpixel_conservative touching_wall_conservative resting_lift_conservative paper_cereal_box)
  add_test(NAME exact.${fixture} COMMAND visaccess compare ${CMAKE_CURRENT_SOURCE_DIR}/${fixture}.yaml --exact)
  set_tests_properties(exact.${fixture} PROPERTIES LABELS exact)
endforeach()
# The plain mode's miss, pinned: both oracles call the block and the gripper free past a
# 0.3-pixel rod, four false accepts, which compare --exact must find.
add_test(NAME exact.thin_rod_subpixel COMMAND visaccess compare ${CMAKE_CURRENT_SOURCE_DIR}/thin_rod_subpixel.yaml --exact)
set_tests_properties(exact.thin_rod_subpixel PROPERTIES LABELS exact
  PASS_REGULAR_EXPRESSION "thin_rod_subpixel: 4 false accept\\(s\\) in its own mode \\(plain\\)")
