# The engine as layers, each its own static library linking only the layers below it:
#
#   core  <-  world  <-  io (files, the scene loader: it builds worlds)
#              ^
#   core  <-  oracle (view, cells, the Oracle interface)  <-  gl, raycast
#   oracle, world  <-  analysis (and its result JSON)  <-  report, compare, exact
#   everything  <-  cli (the visaccess executable)
#
# A layer's include path holds its own headers and those of the layers it links, nothing
# else: its headers are linked one by one into build/layers/<layer>/visaccess/<dir>/, so an
# include reaching above the layer is a compile error, not a convention. Every include names
# the project ("visaccess/core/mesh.hpp"), in the source as in an installed tree, where the
# headers lie under include/visaccess/<dir>/ (cmake/visaccessConfig.cmake.in).
set(visaccess_engine_dir ${CMAKE_CURRENT_SOURCE_DIR})
set(visaccess_layers_root ${PROJECT_BINARY_DIR}/layers)
set(VISACCESS_INSTALLED_LAYERS "" CACHE INTERNAL "")

# visaccess_layer(NAME DIR SOURCES ... [PUBLIC deps...] [PRIVATE deps...] [NOT_INSTALLED]):
# the library visaccess_NAME from the current folder's SOURCES, with the headers of DIR
# (relative to engine/, not its subfolders') as its own.
function(visaccess_layer name dir)
  cmake_parse_arguments(L "NOT_INSTALLED" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  set(target visaccess_${name})
  add_library(${target} STATIC ${L_SOURCES})
  add_library(visaccess::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  file(GLOB headers CONFIGURE_DEPENDS ${visaccess_engine_dir}/${dir}/*.hpp)
  set(root ${visaccess_layers_root}/${name})
  file(REMOVE_RECURSE ${root})
  file(MAKE_DIRECTORY ${root}/visaccess/${dir})
  foreach(header ${headers})
    get_filename_component(file ${header} NAME)
    file(CREATE_LINK ${header} ${root}/visaccess/${dir}/${file} SYMBOLIC)
  endforeach()
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${root}> $<INSTALL_INTERFACE:include>)
  target_link_libraries(${target} PUBLIC ${L_PUBLIC} PRIVATE $<BUILD_INTERFACE:visaccess_warnings> ${L_PRIVATE})
  if(NOT L_NOT_INSTALLED)
    install(FILES ${headers} DESTINATION include/visaccess/${dir})
    set(VISACCESS_INSTALLED_LAYERS ${VISACCESS_INSTALLED_LAYERS} ${target} CACHE INTERNAL "")
  endif()
endfunction()

visaccess_layer(core core
  SOURCES core/error.cpp core/mesh.cpp core/pose.cpp core/process_memory.cpp core/safe_write.cpp core/system_library.cpp core/timers.cpp
  PUBLIC Eigen3::Eigen
  PRIVATE ${CMAKE_DL_LIBS})
visaccess_layer(world world
  SOURCES world/world.cpp world/polygon.cpp world/clip_geometry.cpp world/contact_curve.cpp
          world/octree.cpp world/capture.cpp world/side_erosion.cpp world/query_bodies.cpp
  PUBLIC visaccess_core
  PRIVATE octomap octomath)
target_include_directories(visaccess_world SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
# assimp is opened at run time (io/mesh_file.cpp): only its headers are used here.
visaccess_layer(io io
  SOURCES io/yaml_doc.cpp io/mesh_file.cpp io/point_cloud.cpp io/scene_loader.cpp io/urdf_gripper.cpp io/moveit_scene.cpp
          io/moveit_scene_writer.cpp
          io/clouds/cloud_common.cpp io/clouds/ply_reader.cpp io/clouds/pcd_reader.cpp io/clouds/xyz_reader.cpp
          io/clouds/pcd_header.cpp io/clouds/atomic_file.cpp io/clouds/ply_writer.cpp io/clouds/pcd_writer.cpp
          io/clouds/xyz_writer.cpp
          io/meshes/ply_screen.cpp io/meshes/stl_screen.cpp io/meshes/obj_screen.cpp
          io/urdf/urdf_document.cpp io/urdf/urdf_geometry.cpp
  PUBLIC visaccess_world yaml-cpp)
# PCD's DATA binary_compressed is LZF: Debian's liblzf-dev (scripts/setup), its header in
# include/liblzf/. Linked by path: the installed package's link line names the same file.
find_path(VISACCESS_LZF_INCLUDE_DIR lzf.h PATH_SUFFIXES liblzf)
find_library(VISACCESS_LZF_LIBRARY lzf)
if(NOT VISACCESS_LZF_INCLUDE_DIR OR NOT VISACCESS_LZF_LIBRARY)
  message(FATAL_ERROR "visaccess needs liblzf (lzf.h and liblzf, for PCD DATA binary_compressed): "
                      "apt-get install liblzf-dev, or run scripts/setup")
endif()
target_include_directories(visaccess_io SYSTEM PRIVATE ${VISACCESS_LZF_INCLUDE_DIR})
target_link_libraries(visaccess_io PRIVATE ${VISACCESS_LZF_LIBRARY})
target_include_directories(visaccess_io SYSTEM PRIVATE $<TARGET_PROPERTY:assimp::assimp,INTERFACE_INCLUDE_DIRECTORIES>)
# Grippers from URDF (io/urdf_gripper.cpp): Debian's liburdfdom-dev (scripts/setup), the parser
# ROS and MoveIt read robot descriptions with. It brings console_bridge (its messages, caught)
# and TinyXML 2.6 (libtinyxml-dev, which it parses with and whose element rows give the
# errors their lines). Linked, not opened at run time: its three libraries cost ~0.1 ms of
# start-up (about 2000 relocations), where assimp's 42k cost 9 ms.
find_package(urdfdom CONFIG QUIET)
find_path(VISACCESS_TINYXML_INCLUDE_DIR tinyxml.h)
if(NOT urdfdom_FOUND OR NOT TARGET urdfdom::urdfdom_model OR NOT VISACCESS_TINYXML_INCLUDE_DIR)
  message(FATAL_ERROR "visaccess needs liburdfdom (urdf_parser/urdf_parser.h and liburdfdom_model, with TinyXML's "
                      "tinyxml.h), for grippers from URDF: apt-get install liburdfdom-dev, or run scripts/setup")
endif()
target_include_directories(visaccess_io SYSTEM PRIVATE ${VISACCESS_TINYXML_INCLUDE_DIR})
target_link_libraries(visaccess_io PRIVATE urdfdom::urdfdom_model)
visaccess_layer(oracle oracle
  SOURCES oracle/view.cpp oracle/cell_selection.cpp oracle/conservative_environment.cpp oracle/environment_chunks.cpp
          oracle/query_proof.cpp oracle/free_space_proof.cpp oracle/blocked_proof.cpp oracle/shaded_render.cpp
  PUBLIC visaccess_world)
visaccess_layer(analysis analysis
  SOURCES analysis/contact_order.cpp analysis/quality.cpp analysis/analysis.cpp analysis/coarse_cells.cpp analysis/expectation.cpp
          analysis/work_bound.cpp analysis/result_json.cpp analysis/grasp_output.cpp analysis/access_map.cpp
          analysis/map_json.cpp
  PUBLIC visaccess_oracle nlohmann_json::nlohmann_json)
visaccess_layer(compare compare
  SOURCES compare/paired_oracle.cpp compare/result_diff.cpp
  PUBLIC visaccess_analysis)
visaccess_layer(report report
  SOURCES report/summary.cpp report/png.cpp report/bitmap_font.cpp report/drawing.cpp
          report/query_picture.cpp report/scene_drawing.cpp report/scene_picture.cpp report/contact_sheet.cpp
          report/map_picture.cpp
  PUBLIC visaccess_analysis nlohmann_json::nlohmann_json
  PRIVATE PNG::PNG)

add_subdirectory(oracle/gl)
add_subdirectory(oracle/raycast)

# The engine: every layer but the command line and the exact-geometry checker, so tests,
# benches and users (find_package(visaccess): visaccess::engine) link the same code.
add_library(visaccess_engine INTERFACE)
add_library(visaccess::engine ALIAS visaccess_engine)
set_target_properties(visaccess_engine PROPERTIES EXPORT_NAME engine)
target_link_libraries(visaccess_engine INTERFACE
  visaccess_core visaccess_world visaccess_io visaccess_oracle visaccess_analysis
  visaccess_compare visaccess_report visaccess_gl visaccess_raycast)

add_subdirectory(exact)

# The command line, on top of everything, twice: visaccess, and visaccess-exact, the same
# with the exact checker (FCL) for compare --exact and map --exact, which visaccess hands
# those commands to. FCL's libraries take about 9 ms to load (a third of `visaccess --help`),
# and no other command needs them. The commands that do not change with the checker are
# compiled once, for both (CI builds everything twice on 2 cores).
add_library(visaccess_cli_common OBJECT cli/main.cpp cli/command_line.cpp cli/scene_analysis.cpp
            cli/analyze_command.cpp cli/check_command.cpp cli/render_command.cpp cli/diff_command.cpp
            cli/world_commands.cpp cli/cloud_commands.cpp cli/moveit_commands.cpp)
target_include_directories(visaccess_cli_common PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(visaccess_cli_common PRIVATE visaccess_engine visaccess_warnings CLI11::CLI11)
foreach(cli visaccess visaccess-exact)
  add_executable(${cli} cli/compare_command.cpp cli/map_command.cpp $<TARGET_OBJECTS:visaccess_cli_common>)
  target_include_directories(${cli} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${cli} PRIVATE visaccess_engine visaccess_warnings CLI11::CLI11)
  set_target_properties(${cli} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endforeach()
target_link_libraries(visaccess-exact PRIVATE visaccess_exact)
target_compile_definitions(visaccess-exact PRIVATE VISACCESS_WITH_EXACT=1)
add_dependencies(visaccess visaccess-exact)  # built together: one runs the other

add_subdirectory(tests)

# libFuzzer targets (clang only; scripts/fuzz builds them in build/fuzz).
option(VISACCESS_FUZZ "Build the libFuzzer targets in engine/fuzz (needs clang)" OFF)
if(VISACCESS_FUZZ)
  add_subdirectory(fuzz)
endif()
