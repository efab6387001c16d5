# One ctest entry per fixture (label `fixture`): the scene's expect: block must hold.
file(GLOB visaccess_fixtures CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.yaml)
foreach(scene ${visaccess_fixtures})
  get_filename_component(fixture ${scene} NAME_WE)
  add_test(NAME fixture.${fixture} COMMAND visaccess check ${scene})
  set_tests_properties(fixture.${fixture} PROPERTIES LABELS fixture)
endforeach()
