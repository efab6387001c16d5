# libFuzzer targets (issue 11), built only with -DVISACCESS_FUZZ=ON and clang (scripts/fuzz
# configures build/fuzz so). The engine library is instrumented for coverage and built with
# ASan and UBSan in that build folder; every executable there links the sanitizer runtimes.
# The same sources are replayed under ctest in every build (engine/tests/reliability).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "VISACCESS_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
endif()
set(sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
target_compile_options(visaccess_engine PRIVATE -fsanitize=fuzzer-no-link ${sanitizers})
target_link_options(visaccess_engine INTERFACE -fsanitize=address,undefined)

foreach(target scene object gripper mesh point_cloud)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE visaccess_engine visaccess_warnings yaml-cpp)
  target_compile_definitions(fuzz_${target} PRIVATE VISACCESS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer ${sanitizers})
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer ${sanitizers})
  set_target_properties(fuzz_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endforeach()
