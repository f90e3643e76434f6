#include "render/render_command.h"

#include <chrono>
#include <cstdio>
#include <stdexcept>

#include "io/atomic_file.h"
#include "render/camera.h"
#include "render/colors.h"
#include "render/command_input.h"
#include "render/frame_labels.h"
#include "render/renderer.h"
#include "render/scene.h"

namespace packsim::render {

namespace {

const char* kWhere = "packsim render";

}  // namespace

int render_command(const RenderOptions& options) {
  // Every input is checked before the OpenGL context exists or a byte is written.
  int width = 0, height = 0;
  parse_size(options.size, "--size", width, height);
  ViewSpec view;
  std::optional<ClipPlane> clip;
  ColorChoice color = parse_color_by(options.color_by);
  try {
    view = parse_view(options.view);
    if (options.clip) clip = parse_clip(*options.clip);
  } catch (const std::invalid_argument& e) {
    bad_input(kWhere, e.what());
  }
  if (options.fit != "all" && options.fit != "particles") {
    bad_input(kWhere, "--fit: expected all or particles (got '" + options.fit + "')");
  }
  if (options.supersample < 1 || options.supersample > 4) {
    bad_input(kWhere, "--supersample must be 1 ... 4 (got " + std::to_string(options.supersample) + ")");
  }
  check_output_file(options.out, options.force, "-o", ".png");
  DumpFrame frame = read_dump_frame(options.dump_path, options.frame);
  std::string scenario_used;
  const std::optional<PreparedRun> run =
      scenario_for_dump(options.dump_path, options.scenario_path, options.sets, &scenario_used);
  // A dump without the labels (another program's) is analysed against its container.
  if (run) add_missing_labels(frame, color, *run);
  std::vector<bool> drawn;  // the legend counts what is drawn
  if (clip) {
    for (const ParticleRecord& p : frame.snapshot.particles) drawn.push_back(clip->keeps(p.position_m));
  }
  ParticleColors colors;
  try {
    colors = particle_colors(frame, color, drawn);
  } catch (const std::invalid_argument& e) {
    bad_input(options.dump_path, e.what());
  }

  const auto start = std::chrono::steady_clock::now();
  const Scene scene = build_scene_for_run(frame.snapshot, colors.rgb, run ? &*run : nullptr, clip,
                                          options.fit == "particles" ? Fit::Particles : Fit::All);
  const Camera camera = frame_camera(view, scene.extent, width, height);
  RenderSettings settings;
  settings.supersample = options.supersample;
  settings.shadows = options.shadows;
  settings.ambient_occlusion = options.ambient_occlusion;
  Renderer renderer;
  const Image image = renderer.render(scene, camera, settings);
  write_file_atomically(options.out, encode_png(image));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::printf("wrote %s: %d x %d, %zu spheres, %zu dice%s, view %s, colour by %s | %.2f s\n", options.out.c_str(), width,
              height, scene.spheres.size(), scene.dice.size(),
              clip ? (" (" + std::to_string(frame.snapshot.particles.size() - scene.spheres.size() - scene.dice.size()) +
                      " cut away)").c_str()
                   : "",
              options.view.c_str(), colors.legend.c_str(), seconds);
  std::printf("container: %s\n", run ? (run->container.kind() + " from " + scenario_used).c_str()
                                     : "none (no --scenario and no scenario.resolved.toml beside the dump)");
  return 0;
}

}  // namespace packsim::render
