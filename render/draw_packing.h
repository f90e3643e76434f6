// draw_packing: one image of one packing frame, the work of `packsim render` after its files
// are read, shared with the Python module's packsim.render so that both draw alike.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "io/lammps_dump.h"
#include "render/camera.h"
#include "render/colors.h"
#include "render/image.h"
#include "render/renderer.h"
#include "render/scene.h"
#include "run/prepare_run.h"

namespace packsim::render {

// How to draw, as the user wrote it (packsim render's options).
struct DrawOptions {
  std::string size = "1600x1200";  // WIDTHxHEIGHT
  std::string view = "iso";
  std::string color_by = "auto";
  std::optional<std::string> clip;
  std::string fit = "all";  // all | particles
  int supersample = 2;      // 1 ... 4
  bool shadows = true;
  bool ambient_occlusion = true;
};

// The same, checked and parsed.
struct DrawRequest {
  int width_px = 0, height_px = 0;
  ViewSpec view;
  ColorChoice color;
  std::optional<ClipPlane> clip;
  Fit fit = Fit::All;
  RenderSettings settings;
};

// Bad input throws InputError ("packsim render: error: ..."), before any OpenGL work.
DrawRequest parse_draw_options(const DrawOptions& options);

struct Drawing {
  Image image;
  std::size_t spheres = 0, dice = 0, cut_away = 0;
  std::string legend;  // what the colours mean, with counts of what is drawn
};

// Draws `frame` in `run`'s container (none when null). A frame without the labels the
// colouring needs gets them computed against the container (render/frame_labels.h).
Drawing draw_packing(DumpFrame frame, const PreparedRun* run, const DrawRequest& request);

}  // namespace packsim::render
