# packsim_render: offscreen OpenGL on OSMesa (Mesa's llvmpipe: no display, GPU or X server,
# so it runs in CI), PNG output with libpng, and the commands built on them (render, figures,
# landscape, report). It reads Snapshots and Containers; it never sees the World.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)

file(GLOB RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(packsim_render STATIC ${RENDER_SOURCES})
# Headers are included as "render/<file>.h", next to packsim_core's "io/...", "geometry/...".
target_include_directories(packsim_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(packsim_render PUBLIC packsim_core CLI11::CLI11
                                     PRIVATE PkgConfig::OSMESA PkgConfig::LIBPNG)

# Timed command for the 15 000-sphere frame (docs/rendering.md); not part of the tests.
add_executable(bench_render bench/render_bench.cpp)
target_link_libraries(bench_render PRIVATE packsim_render)
