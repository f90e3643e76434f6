# libFuzzer targets (clang; CMakePresets.json preset `fuzz`, docs/reliability.md). The
# libraries are built with -fsanitize=fuzzer-no-link (CMakeLists.txt); -fsanitize=fuzzer adds
# libFuzzer's main here. The ordinary build replays the same targets' corpus as tests
# (tests/CMakeLists.txt, label `fuzz`).
foreach(target scenario dump mesh)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE packsim_core)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endforeach()
