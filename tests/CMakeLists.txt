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
