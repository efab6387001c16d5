# libFuzzer targets (issue 11), built only with -DVISACCESS_FUZZ=ON and clang (scripts/fuzz
# configures build/fuzz/address and build/fuzz/undefined so). The engine library is
# instrumented for coverage and built with the sanitizers of VISACCESS_FUZZ_SANITIZERS in
# that build folder; every executable there links their runtimes. The same sources are
# replayed under ctest in every build (engine/tests/reliability).
#
# Two variants, because assimp's OBJ reader fills a fresh 16 MiB buffer on every file, which
# under ASan (large blocks always newly mapped) costs ~80 ms a run: "address,undefined" finds
# memory errors, "undefined" alone runs ~10x faster to grow the shared corpus, and the ASan
# variant then replays all of that corpus.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "VISACCESS_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
endif()
set(VISACCESS_FUZZ_SANITIZERS "address,undefined" CACHE STRING "Sanitizers of the fuzz build: address,undefined or undefined")
set(sanitizers -fsanitize=${VISACCESS_FUZZ_SANITIZERS} -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
target_link_options(visaccess_engine INTERFACE -fsanitize=${VISACCESS_FUZZ_SANITIZERS})
# The layers the fuzzers reach (the oracles are never called from them).
foreach(layer core world io oracle analysis compare report)
  target_compile_options(visaccess_${layer} PRIVATE -fsanitize=fuzzer-no-link ${sanitizers}
    -fsanitize-coverage-ignorelist=${CMAKE_CURRENT_SOURCE_DIR}/coverage_ignorelist.txt)
  # The ignorelist is an input of every engine object: editing it rebuilds them.
  get_target_property(layer_sources visaccess_${layer} SOURCES)
  set_source_files_properties(${layer_sources} TARGET_DIRECTORY visaccess_${layer}
    PROPERTIES OBJECT_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/coverage_ignorelist.txt)
endforeach()

foreach(target scene object gripper mesh point_cloud result moveit_scene urdf)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE visaccess_engine visaccess_warnings yaml-cpp)
  target_compile_definitions(fuzz_${target} PRIVATE VISACCESS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer ${sanitizers})
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer ${sanitizers})
  set_target_properties(fuzz_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endforeach()
