find_package(GTest REQUIRED)
include(GoogleTest)

# One GoogleTest binary per source folder; tests/<module>/*.cpp mirror src/<module>/.
# Long physics runs carry the ctest label "slow"; hard cases "stability".
function(packsim_test_binary name)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(test_${name} ${sources} ${CMAKE_CURRENT_SOURCE_DIR}/support/test_support.cpp)
  target_include_directories(test_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${VORO_INCLUDE_DIR})
  target_link_libraries(test_${name} PRIVATE packsim_core GTest::gtest_main)
  if(name STREQUAL "render")
    target_link_libraries(test_${name} PRIVATE packsim_render)
  endif()
  if(name MATCHES "^(sim|run|cli|render|stability)$")
    target_link_libraries(test_${name} PRIVATE packsim_sim_float)
    add_dependencies(test_${name} packsim packsim-double)
  endif()
  target_compile_definitions(test_${name} PRIVATE
    PACKSIM_BIN="$<TARGET_FILE:packsim>"
    PACKSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(test_${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${name})
endfunction()

foreach(module scenario geometry sim io analysis run cli render stability)
  packsim_test_binary(${module})
endforeach()

# The fuzz targets (tests/fuzz/) run once on each file of their seed corpus, which holds every
# input a fuzzer found trouble with, so the ordinary build keeps them fixed. From the
# repository root, as the fuzzers run in CI: a scenario may name a mesh in assets/.
foreach(target scenario dump mesh)
  add_executable(fuzz_replay_${target} fuzz/fuzz_${target}.cpp fuzz/replay_main.cpp)
  target_link_libraries(fuzz_replay_${target} PRIVATE packsim_core)
  add_test(NAME fuzz_corpus.${target}
           COMMAND fuzz_replay_${target} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${target}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(fuzz_corpus.${target} PROPERTIES LABELS fuzz TIMEOUT 300)
endforeach()

# The Python module's tests (tests/python/, pytest from Debian's python3-pytest): one ctest
# per file, run by the interpreter the module was built for, with build/python on its path.
if(PACKSIM_PYTHON)
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(test_file ${python_tests})
    get_filename_component(test_name ${test_file} NAME_WE)
    add_test(NAME python.${test_name}
             COMMAND ${PACKSIM_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(python.${test_name} PROPERTIES
      LABELS python TIMEOUT 600
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PACKSIM_BIN=$<TARGET_FILE:packsim>;PACKSIM_BUILD_DIR=${CMAKE_BINARY_DIR};MPLBACKEND=Agg")
  endforeach()
endif()
