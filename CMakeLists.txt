cmake_minimum_required(VERSION 3.25)
project(packsim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The libraries are linked into the Python module (python/) as well as the programs, so they are
# compiled position-independent once rather than twice. -fno-semantic-interposition lets the
# compiler inline and call directly within a library as it does without -fPIC (nothing of ours
# is meant to be interposed): without it the default scenario ran 1.7 % slower.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options(-fno-semantic-interposition)

# Every dependency is a Debian package (scripts/install-deps.sh installs them).
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet)
pkg_check_modules(BULLET64 REQUIRED IMPORTED_TARGET bullet-float64)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(assimp REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)
find_package(nanoflann REQUIRED)
# Voro++ ships neither a CMake nor a pkg-config file.
find_path(VORO_INCLUDE_DIR voro++.hh PATH_SUFFIXES voro++ REQUIRED)
find_library(VORO_LIBRARY voro++ REQUIRED)
# qhull's reentrant C library (libqhull-dev: Qhull::qhull_r) builds the convex containers'
# hulls in O(n log n); the brute force it replaced took 55 s for a 512-sided cylinder.
find_package(Qhull REQUIRED CONFIG)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# Sanitizer builds (CMakePresets.json: `asan`, `fuzz`; docs/reliability.md). Every target is
# instrumented; executables get the suppressions and options of tests/sanitizers/ compiled in,
# so tests, the programs they start and the fuzzers find them without any environment.
set(PACKSIM_SANITIZE "" CACHE STRING
    "Sanitizers to build with, as -fsanitize takes them (e.g. address,undefined,float-cast-overflow)")
option(PACKSIM_FUZZ "Build the libFuzzer targets (tests/fuzz/; needs clang)" OFF)
if(PACKSIM_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "PACKSIM_FUZZ needs clang (libFuzzer): CXX=clang++ cmake ...")
endif()
if(PACKSIM_SANITIZE OR PACKSIM_FUZZ)
  set(sanitizers ${PACKSIM_SANITIZE})
  if(PACKSIM_FUZZ)
    # Coverage for libFuzzer in every library; -fsanitize=fuzzer (its main) only in the targets.
    set(sanitizers "fuzzer-no-link,${sanitizers}")
    string(REGEX REPLACE ",$" "" sanitizers "${sanitizers}")
  endif()
  # -fno-sanitize-recover: undefined behaviour stops the program, so a test or fuzzer fails on it.
  add_compile_options(-fsanitize=${sanitizers} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${sanitizers})
endif()

# packsim_core: everything that does not touch Bullet, compiled once.
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS
  src/scenario/*.cpp src/geometry/*.cpp src/io/*.cpp src/feeders/*.cpp src/run/*.cpp src/analysis/*.cpp)
add_library(packsim_core STATIC ${CORE_SOURCES})
target_include_directories(packsim_core PUBLIC src)
target_compile_definitions(packsim_core PUBLIC PACKSIM_VERSION="${PROJECT_VERSION}")
target_link_libraries(packsim_core PUBLIC Eigen3::Eigen assimp::assimp tomlplusplus::tomlplusplus
                                          nlohmann_json::nlohmann_json Threads::Threads nanoflann::nanoflann
                                          ${VORO_LIBRARY})
target_link_libraries(packsim_core PRIVATE Qhull::qhull_r)
target_include_directories(packsim_core PRIVATE ${VORO_INCLUDE_DIR})
if(PACKSIM_SANITIZE OR PACKSIM_FUZZ)
  # Compiled into each executable that links packsim_core (not into the libraries), with the
  # suppression files' folder written in.
  configure_file(tests/sanitizers/sanitizer_defaults.cpp.in sanitizer_defaults.cpp @ONLY)
  target_sources(packsim_core INTERFACE
    $<$<STREQUAL:$<TARGET_PROPERTY:TYPE>,EXECUTABLE>:${CMAKE_BINARY_DIR}/sanitizer_defaults.cpp>)
endif()

# packsim_sim_<precision>: the only Bullet user (src/sim), compiled once per Bullet precision.
# Float and double Bullet export the same symbols, so they cannot share one binary: the
# program is built twice (packsim and packsim-double) and `packsim` hands a run whose
# solver.precision is "double" to its sibling.
file(GLOB SIM_SOURCES CONFIGURE_DEPENDS src/sim/*.cpp)
foreach(prec float double)
  add_library(packsim_sim_${prec} STATIC ${SIM_SOURCES})
  target_include_directories(packsim_sim_${prec} PUBLIC src)
  target_link_libraries(packsim_sim_${prec} PUBLIC Eigen3::Eigen)
endforeach()
target_link_libraries(packsim_sim_float PRIVATE PkgConfig::BULLET)
target_link_libraries(packsim_sim_double PRIVATE PkgConfig::BULLET64)
target_link_libraries(packsim_sim_float INTERFACE PkgConfig::BULLET)
target_link_libraries(packsim_sim_double INTERFACE PkgConfig::BULLET64)

add_subdirectory(render)

add_executable(packsim src/cli/main.cpp)
target_link_libraries(packsim PRIVATE packsim_core packsim_sim_float packsim_render CLI11::CLI11)
add_executable(packsim-double src/cli/main.cpp)
target_link_libraries(packsim-double PRIVATE packsim_core packsim_sim_double packsim_render CLI11::CLI11)
set_target_properties(packsim packsim-double PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
include(GNUInstallDirs)
install(TARGETS packsim packsim-double RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

option(PACKSIM_PYTHON "Build the Python module (python/, docs/python.md)" ON)
if(PACKSIM_PYTHON)
  add_subdirectory(python)
endif()

option(PACKSIM_BENCHMARKS "Build the benchmarks (bench/)" ON)
if(PACKSIM_BENCHMARKS)
  add_subdirectory(bench)
endif()

option(PACKSIM_TESTS "Build the test suite" ON)
if(PACKSIM_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(PACKSIM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
