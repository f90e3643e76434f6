// Fuzz target: a container mesh file, loaded and made a container as prepare_run does.
// Input: the first byte picks the format (its value mod 2: .stl, .obj, which is how the
// loader's assimp chooses its reader), the rest is the file.
// Not .ply: assimp 5.2.5's PLY reader corrupts the heap on some malformed files (AddressSanitizer
// stops on its own broken bookkeeping, "CHECK failed: asan_allocator.cpp:210", after a few
// thousand inputs; the library is not instrumented, so no single input shows where). That is
// the library's, and fuzzing it would fail CI at random; the PLY findings so far are tests in
// tests/geometry/mesh_loader_test.cpp, and reading PLY without assimp is left to do.
// Expected outcomes: a container, or packsim::GeometryError (the CLI reports it against
// container.file). Findings: any other exception, a crash, a hang, a sanitizer report.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "fuzz_support.h"
#include "geometry/container.h"
#include "geometry/geometry_error.h"
#include "geometry/mesh_loader.h"

namespace {

// One file per process, rewritten per input, removed at exit.
struct TempFile {
  std::string stem = (std::filesystem::temp_directory_path() / ("packsim-fuzz-mesh-" + std::to_string(getpid()))).string();
  std::string path;
  ~TempFile() {
    for (const char* ext : {".stl", ".obj"}) std::filesystem::remove(stem + ext);
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace packsim;
  if (size == 0) return 0;
  static TempFile file;
  static const char* const kExtensions[] = {".stl", ".obj"};
  file.path = file.stem + kExtensions[data[0] % 2];
  {
    std::ofstream out(file.path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
    if (!out) fuzz::finding("cannot write " + file.path);
  }
  try {
    const Container c = Container::from_mesh("mesh", load_closed_mesh(file.path, 1.0));
    // What prepare_run asks of a container (check_capacity), but for the feed area: its
    // 256 x 256 raster of inside tests takes 3 s a cube here (fuzz_scenario covers it).
    (void)c.volume_below_m3(c.rim_height_m());
    (void)c.wall_distance_m(0.5 * (c.bounds_m().lo + c.bounds_m().hi));
  } catch (const GeometryError&) {
    return 0;
  }
  return 0;
}
