cmake_minimum_required(VERSION 3.25)
project(visaccess VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(VISACCESS_WITH_OSMESA "Build the OSMesa GL backend" ON)
option(VISACCESS_WITH_EGL "Build the EGL GL backend" ON)
option(VISACCESS_BENCHES "Build the bench programs (bench/) and their tests" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(assimp REQUIRED)
find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)  # the ray caster's queries (Embree itself uses it too)
find_package(octomap REQUIRED)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)
find_package(CLI11 2 REQUIRED)  # the command line's parser (Debian's libcli11-dev)
find_package(PkgConfig REQUIRED)
if(VISACCESS_WITH_OSMESA)
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
endif()
if(VISACCESS_WITH_EGL)
  pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
endif()
if(NOT VISACCESS_WITH_OSMESA AND NOT VISACCESS_WITH_EGL)
  message(FATAL_ERROR "visaccess needs at least one GL backend (OSMesa or EGL)")
endif()

# Warnings for our own targets only.
add_library(visaccess_warnings INTERFACE)
target_compile_options(visaccess_warnings INTERFACE
  $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion>)

enable_testing()
include(cmake/CheckCases.cmake)  # one ctest entry per check.hpp case
add_subdirectory(engine)
add_subdirectory(bench)
add_subdirectory(scenes)

# Installing the engine (cmake --install): headers under include/visaccess/<layer>/, the
# layers' static libraries, the visaccess executable and a package configuration exporting
# visaccess::engine, so that find_package(visaccess) works from another project.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(visaccess_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/visaccess)
install(TARGETS visaccess_engine ${VISACCESS_INSTALLED_LAYERS} visaccess_glad EXPORT visaccessTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS visaccess visaccess-exact RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT visaccessTargets NAMESPACE visaccess:: DESTINATION ${visaccess_cmake_dir})
configure_package_config_file(cmake/visaccessConfig.cmake.in ${PROJECT_BINARY_DIR}/visaccessConfig.cmake
                              INSTALL_DESTINATION ${visaccess_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/visaccessConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/visaccessConfig.cmake ${PROJECT_BINARY_DIR}/visaccessConfigVersion.cmake
        DESTINATION ${visaccess_cmake_dir})

# The installed tree is enough for a project of one's own: install into the build folder,
# build engine/tests/install/consumer against it, run it on the paper's scene.
add_test(NAME install.consumer_builds_and_runs
         COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DPREFIX=${PROJECT_BINARY_DIR}/install-test
                 -DCONSUMER=${PROJECT_SOURCE_DIR}/engine/tests/install/consumer
                 -DCONSUMER_BUILD=${PROJECT_BINARY_DIR}/install-test-consumer -DCXX=${CMAKE_CXX_COMPILER}
                 -DSCENE=${PROJECT_SOURCE_DIR}/scenes/paper_cereal_box.yaml
                 -P ${PROJECT_SOURCE_DIR}/engine/tests/install/install_and_consume.cmake)
set_tests_properties(install.consumer_builds_and_runs PROPERTIES LABELS install TIMEOUT 300)
