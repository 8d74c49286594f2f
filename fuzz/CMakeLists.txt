# libFuzzer targets (CMake preset 'fuzz', run by scripts/fuzz.sh; docs/fuzzing.md).
# The preset compiles everything with -fsanitize=fuzzer-no-link,address,undefined, so the library is
# instrumented for coverage; a fuzz target adds libFuzzer's main with -fsanitize=fuzzer at link time.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "DPM_BUILD_FUZZERS needs clang (libFuzzer); configure with the 'fuzz' preset")
endif()

add_custom_target(fuzzers)

# dpm_fuzz_target(<name> <source>): one libFuzzer executable that links the library.
# Also list <name> in fuzz/targets.txt, with its seed folders and dictionary, for scripts/fuzz.sh.
function(dpm_fuzz_target name source)
  add_executable(${name} ${source})
  target_compile_options(${name} PRIVATE -Wall -Wextra -Wpedantic)
  target_link_libraries(${name} PRIVATE dpm)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(fuzzers ${name})
endfunction()

dpm_fuzz_target(fuzz_case_reader fuzz_case_reader.cpp)
dpm_fuzz_target(fuzz_checkpoint_reader fuzz_checkpoint_reader.cpp)
target_compile_definitions(fuzz_checkpoint_reader PRIVATE DPM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
dpm_fuzz_target(fuzz_case_run fuzz_case_run.cpp)
