#include "render/draw_packing.h"

#include <stdexcept>

#include "render/command_input.h"
#include "render/frame_labels.h"

namespace packsim::render {

namespace {

const char* kWhere = "packsim render";

}  // namespace

DrawRequest parse_draw_options(const DrawOptions& options) {
  DrawRequest r;
  parse_size(options.size, "--size", r.width_px, r.height_px);
  r.color = parse_color_by(options.color_by);
  try {
    r.view = parse_view(options.view);
    if (options.clip) r.clip = parse_clip(*options.clip);
  } catch (const std::invalid_argument& e) {
    bad_input(kWhere, e.what());
  }
  if (options.fit != "all" && options.fit != "particles") {
    bad_input(kWhere, "--fit: expected all or particles (got '" + options.fit + "')");
  }
  r.fit = options.fit == "particles" ? Fit::Particles : Fit::All;
  if (options.supersample < 1 || options.supersample > 4) {
    bad_input(kWhere, "--supersample must be 1 ... 4 (got " + std::to_string(options.supersample) + ")");
  }
  r.settings.supersample = options.supersample;
  r.settings.shadows = options.shadows;
  r.settings.ambient_occlusion = options.ambient_occlusion;
  return r;
}

Drawing draw_packing(DumpFrame frame, const PreparedRun* run, const DrawRequest& request) {
  if (run) add_missing_labels(frame, request.color, *run);
  std::vector<bool> drawn;  // the legend counts what is drawn
  if (request.clip) {
    for (const ParticleRecord& p : frame.snapshot.particles) drawn.push_back(request.clip->keeps(p.position_m));
  }
  ParticleColors colors;
  try {
    colors = particle_colors(frame, request.color, drawn);
  } catch (const std::invalid_argument& e) {
    bad_input(kWhere, e.what());
  }
  const Scene scene = build_scene_for_run(frame.snapshot, colors.rgb, run, request.clip, request.fit);
  const Camera camera = frame_camera(request.view, scene.extent, request.width_px, request.height_px);
  Renderer renderer;
  Drawing d;
  d.image = renderer.render(scene, camera, request.settings);
  d.spheres = scene.spheres.size();
  d.dice = scene.dice.size();
  d.cut_away = frame.snapshot.particles.size() - d.spheres - d.dice;
  d.legend = colors.legend;
  return d;
}

}  // namespace packsim::render
