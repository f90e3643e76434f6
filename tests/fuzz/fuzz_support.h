// Shared by the fuzz targets (tests/fuzz/fuzz_*.cpp): what counts as a finding besides a
// crash, a hang or a sanitizer report. Each target defines LLVMFuzzerTestOneInput; built with
// clang's -fsanitize=fuzzer it is a libFuzzer program, built with replay_main.cpp it runs the
// seed corpus in the ordinary test suite (tests/CMakeLists.txt).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace packsim::fuzz {

// A broken promise of the code under test (not a crash): print it and abort, which libFuzzer
// and the corpus replay both report with the input that did it.
[[noreturn]] inline void finding(const std::string& what) {
  std::fprintf(stderr, "fuzz finding: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

inline std::string as_text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

}  // namespace packsim::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
