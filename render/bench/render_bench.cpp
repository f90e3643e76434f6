// Time to render the paper's 15 000-sphere case: the ideal HSP crystal of 44 layers (15 180
// spheres, d = 5 mm) in its tetra1 container, 1920 x 1080, coloured by structure.
//   build/render/bench_render [view]        (view as for packsim render; default iso)
// Prints the first frame (context, shader compilation and upload included) and the median
// of 5 further frames, for each quality setting.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "geometry/container_factory.h"
#include "geometry/hsp_lattice.h"
#include "render/colors.h"
#include "render/renderer.h"
#include "render/scene.h"

using namespace packsim;
using namespace packsim::render;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  const std::string view_text = argc > 1 ? argv[1] : "iso";
  const double d = 0.005;
  Snapshot snapshot;
  for (const LatticeNode& n : hsp_fcc_nodes(d, 44)) {
    ParticleRecord p;
    p.position_m = n.position_m;
    p.radius_m = d / 2;
    snapshot.particles.push_back(p);
  }
  ContainerSpec spec;
  spec.kind = ContainerKind::Tetra1;
  spec.edge_m = 0.35;
  const Container container = build_container(spec, "");
  const std::vector<Rgb> colors(snapshot.particles.size(), structure_color(1));
  const Scene scene = build_scene(snapshot, colors, &container);
  const Camera camera = frame_camera(parse_view(view_text), scene.extent, 1920, 1080);

  struct Case {
    const char* name;
    int supersample;
    bool shadows, ao;
  };
  const Case cases[] = {{"supersample 2, shadows, AO (packsim render default)", 2, true, true},
                        {"supersample 1, shadows, AO", 1, true, true},
                        {"supersample 1, no shadows, no AO", 1, false, false}};
  std::printf("%zu spheres, 1920 x 1080, view %s\n", scene.spheres.size(), view_text.c_str());
  for (const Case& c : cases) {
    auto t0 = std::chrono::steady_clock::now();
    Renderer renderer;
    RenderSettings s;
    s.supersample = c.supersample;
    s.shadows = c.shadows;
    s.ambient_occlusion = c.ao;
    renderer.render(scene, camera, s);
    const double first = seconds_since(t0);
    std::vector<double> times;
    for (int i = 0; i < 5; ++i) {
      t0 = std::chrono::steady_clock::now();
      renderer.render(scene, camera, s);
      times.push_back(seconds_since(t0));
    }
    std::sort(times.begin(), times.end());
    std::printf("  %-52s first frame %.3f s, then median %.3f s (min %.3f)\n", c.name, first, times[2], times[0]);
  }
  std::printf("OpenGL: %s\n", Renderer().gl_description().c_str());
  return 0;
}
