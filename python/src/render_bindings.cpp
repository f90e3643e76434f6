// Rendering: the renderer of `packsim render`, into a numpy image (and optionally a PNG).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "arrays.h"
#include "bindings.h"
#include "io/atomic_file.h"
#include "releasing_gil.h"
#include "render/camera.h"
#include "render/colors.h"
#include "render/command_input.h"
#include "render/frame_labels.h"
#include "render/renderer.h"
#include "render/scene.h"

namespace packsim::python {

namespace {

struct RenderArguments {
  int width_px = 1600, height_px = 1200;
  std::string view = "iso", color_by = "auto", fit = "all";
  std::optional<std::string> clip, png;
  int supersample = 2;
  bool shadows = true, ambient_occlusion = true, force = false;
};

// The checks of `packsim render`, with the same messages, before any OpenGL work.
void check(const RenderArguments& a) {
  int width_px = 0, height_px = 0;
  render::parse_size(std::to_string(a.width_px) + "x" + std::to_string(a.height_px), "size", width_px, height_px);
  if (a.fit != "all" && a.fit != "particles") render::bad_input("packsim.render", "fit: expected all or particles (got '" + a.fit + "')");
  if (a.supersample < 1 || a.supersample > 4) {
    render::bad_input("packsim.render", "supersample must be 1 ... 4 (got " + std::to_string(a.supersample) + ")");
  }
  if (a.png) render::check_output_file(*a.png, a.force, "png", ".png");
}

render::Image draw(DumpFrame frame, const NativeScenario* scenario, const RenderArguments& a) {
  render::ViewSpec view;
  std::optional<render::ClipPlane> clip;
  const render::ColorChoice color = render::parse_color_by(a.color_by);
  try {
    view = render::parse_view(a.view);
    if (a.clip) clip = render::parse_clip(*a.clip);
  } catch (const std::invalid_argument& e) {
    render::bad_input("packsim.render", e.what());
  }
  const std::optional<PreparedRun> run = scenario ? std::optional<PreparedRun>(prepare_run(scenario->spec)) : std::nullopt;
  if (run) render::add_missing_labels(frame, color, *run);
  std::vector<bool> drawn;
  if (clip) {
    for (const ParticleRecord& p : frame.snapshot.particles) drawn.push_back(clip->keeps(p.position_m));
  }
  render::ParticleColors colors;
  try {
    colors = render::particle_colors(frame, color, drawn);
  } catch (const std::invalid_argument& e) {
    render::bad_input("packsim.render", e.what());
  }
  const render::Scene scene = render::build_scene_for_run(frame.snapshot, colors.rgb, run ? &*run : nullptr, clip,
                                                          a.fit == "particles" ? render::Fit::Particles : render::Fit::All);
  const render::Camera camera = render::frame_camera(view, scene.extent, a.width_px, a.height_px);
  render::RenderSettings settings;
  settings.supersample = a.supersample;
  settings.shadows = a.shadows;
  settings.ambient_occlusion = a.ambient_occlusion;
  render::Renderer renderer;
  render::Image image = renderer.render(scene, camera, settings);
  if (a.png) write_file_atomically(*a.png, render::encode_png(image));
  return image;
}

}  // namespace

void add_render(py::module_& m) {
  m.def(
      "render",
      [](py::object positions, py::object radii, py::object half_extents, py::object quaternions, py::object types,
         py::object ids, py::object columns, const NativeScenario* scenario, std::pair<int, int> size,
         const std::string& view, const std::string& color_by, std::optional<std::string> clip, const std::string& fit,
         int supersample, bool shadows, bool ambient_occlusion, std::optional<std::string> png, bool force) {
        PackingArrays packing;
        packing.positions = positions;
        packing.radii = radii;
        packing.half_extents = half_extents;
        packing.quaternions = quaternions;
        packing.types = types;
        packing.ids = ids;
        DumpFrame frame;
        frame.snapshot = snapshot_from_arrays(packing);
        frame.extra = columns_from_dict(columns, frame.snapshot.particles.size());
        RenderArguments a;
        a.width_px = size.first;
        a.height_px = size.second;
        a.view = view;
        a.color_by = color_by;
        a.clip = std::move(clip);
        a.fit = fit;
        a.supersample = supersample;
        a.shadows = shadows;
        a.ambient_occlusion = ambient_occlusion;
        a.png = std::move(png);
        a.force = force;
        check(a);
        std::atomic<bool> never{false};
        const render::Image image =
            run_releasing_gil([&] { return draw(std::move(frame), scenario, a); }, never);
        py::array_t<std::uint8_t> out({py::ssize_t(image.height_px), py::ssize_t(image.width_px), py::ssize_t(3)});
        std::copy(image.rgb.begin(), image.rgb.end(), out.mutable_data());
        return out;
      },
      py::arg("positions"), py::arg("radii"), py::arg("half_extents"), py::arg("quaternions"), py::arg("types"),
      py::arg("ids"), py::arg("columns"), py::arg("scenario"), py::arg("size"), py::arg("view"), py::arg("color_by"),
      py::arg("clip"), py::arg("fit"), py::arg("supersample"), py::arg("shadows"), py::arg("ambient_occlusion"),
      py::arg("png"), py::arg("force"));
}

}  // namespace packsim::python
