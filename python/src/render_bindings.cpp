// Rendering: draw_packing, the drawing of `packsim render`, into a numpy image (and a PNG).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "arrays.h"
#include "bindings.h"
#include "io/atomic_file.h"
#include "releasing_gil.h"
#include "render/draw_packing.h"
#include "run/output_file.h"

namespace packsim::python {

void add_render(py::module_& m) {
  m.def(
      "render",
      [](py::object positions, py::object radii, py::object half_extents, py::object quaternions, py::object types,
         py::object ids, py::object columns, const NativeScenario* scenario, std::pair<int, int> size,
         const std::string& view, const std::string& color_by, std::optional<std::string> clip, const std::string& fit,
         int supersample, bool shadows, bool ambient_occlusion, std::optional<std::string> png, bool force) {
        render::DrawOptions options;
        options.size = std::to_string(size.first) + "x" + std::to_string(size.second);
        options.view = view;
        options.color_by = color_by;
        options.clip = std::move(clip);
        options.fit = fit;
        options.supersample = supersample;
        options.shadows = shadows;
        options.ambient_occlusion = ambient_occlusion;
        const render::DrawRequest request = render::parse_draw_options(options);
        if (png) check_output_file(*png, force, "png", ".png");
        DumpFrame frame = dump_frame_of(packing_arrays(positions, radii, half_extents, quaternions, types, ids), columns);
        std::atomic<bool> never{false};
        const render::Image image = run_releasing_gil(
            [&] {
              const std::optional<PreparedRun> run =
                  scenario ? std::optional<PreparedRun>(prepare_run(scenario->spec)) : std::nullopt;
              render::Image drawn = render::draw_packing(std::move(frame), run ? &*run : nullptr, request).image;
              if (png) write_file_atomically(*png, render::encode_png(drawn));
              return drawn;
            },
            never);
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
