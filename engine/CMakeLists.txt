# The engine library: everything but the command line, so tests link the same code.
add_library(visaccess_engine STATIC
  core/error.cpp
  core/mesh.cpp
  core/pose.cpp
  core/safe_write.cpp
  core/timers.cpp
  io/yaml_doc.cpp
  io/mesh_file.cpp
  io/point_cloud.cpp
  io/scene_loader.cpp
  oracle/view.cpp
  oracle/cell_selection.cpp
  oracle/conservative_environment.cpp
  world/world.cpp
  world/polygon.cpp
  world/clip_geometry.cpp
  world/contact_curve.cpp
  world/octree.cpp
  world/capture.cpp
  analysis/contact_order.cpp
  analysis/quality.cpp
  analysis/analysis.cpp
  analysis/expectation.cpp
  report/result_json.cpp
  report/summary.cpp
  report/png.cpp
  report/bitmap_font.cpp
  report/drawing.cpp
  report/query_picture.cpp
  compare/paired_oracle.cpp
  compare/result_diff.cpp
)
target_include_directories(visaccess_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(visaccess_engine
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE visaccess_warnings yaml-cpp assimp::assimp PNG::PNG ${OCTOMAP_LIBRARIES})
target_include_directories(visaccess_engine SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})

add_subdirectory(oracle/gl)
add_subdirectory(oracle/raycast)
add_subdirectory(exact)

add_executable(visaccess cli/main.cpp cli/world_commands.cpp)
target_link_libraries(visaccess PRIVATE visaccess_engine visaccess_gl visaccess_raycast visaccess_exact visaccess_warnings)
set_target_properties(visaccess PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

add_subdirectory(tests)

# libFuzzer targets (clang only; scripts/fuzz builds them in build/fuzz).
option(VISACCESS_FUZZ "Build the libFuzzer targets in engine/fuzz (needs clang)" OFF)
if(VISACCESS_FUZZ)
  add_subdirectory(fuzz)
endif()
