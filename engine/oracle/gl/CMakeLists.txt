# GL entry points come from a glad loader generated at build time from Debian's
# python3-glad (offline: it ships the Khronos XML). Functions are loaded through the
# context's own GetProcAddress: libOSMesa does not export all of them.
find_program(VISACCESS_GLAD_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
set(glad_dir ${CMAKE_CURRENT_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${glad_dir}/src/gl.c ${glad_dir}/include/glad/gl.h
  COMMAND ${VISACCESS_GLAD_PYTHON} -m glad --quiet --reproducible --api gl:core=3.3
          --extensions GL_KHR_debug,GL_ARB_get_program_binary --out-path ${glad_dir} c
  COMMENT "Generating the GL 3.3 core loader with glad"
  VERBATIM)
add_library(visaccess_glad STATIC ${glad_dir}/src/gl.c)
target_include_directories(visaccess_glad SYSTEM PUBLIC $<BUILD_INTERFACE:${glad_dir}/include>)
set_target_properties(visaccess_glad PROPERTIES POSITION_INDEPENDENT_CODE ON)

# libOSMesa and libEGL are opened at run time (core/system_library.hpp), not linked: only their
# headers are used here.
visaccess_layer(gl oracle/gl
  SOURCES gl_context.cpp gl_checks.cpp gl_oracle.cpp gl_oracle_programs.cpp gl_environment_passes.cpp
          gl_occlusion_queries.cpp gl_query_picture.cpp gl_scene_render.cpp program_store.cpp
  PUBLIC visaccess_oracle
  PRIVATE visaccess_glad)
if(VISACCESS_WITH_OSMESA)
  target_sources(visaccess_gl PRIVATE osmesa_context.cpp)
  target_include_directories(visaccess_gl SYSTEM PRIVATE $<TARGET_PROPERTY:PkgConfig::OSMESA,INTERFACE_INCLUDE_DIRECTORIES>)
  target_compile_definitions(visaccess_gl PUBLIC VISACCESS_HAVE_OSMESA=1)
endif()
if(VISACCESS_WITH_EGL)
  target_sources(visaccess_gl PRIVATE egl_context.cpp)
  target_include_directories(visaccess_gl SYSTEM PRIVATE $<TARGET_PROPERTY:PkgConfig::EGL,INTERFACE_INCLUDE_DIRECTORIES>)
  target_compile_definitions(visaccess_gl PUBLIC VISACCESS_HAVE_EGL=1)
endif()
