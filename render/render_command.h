// `packsim render PACKING.dump -o out.png`: one image of a packing (docs/rendering.md).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace packsim::render {

struct RenderOptions {
  std::string dump_path;
  std::optional<std::string> scenario_path;  // default: scenario.resolved.toml beside the dump
  std::vector<std::string> sets;             // --set overrides of the scenario
  std::string view = "iso";
  std::string color_by = "auto";
  std::string size = "1600x1200";
  std::optional<std::string> clip;
  std::string fit = "all";  // all | particles
  int frame = -1;        // dump frame, -1 the last
  int supersample = 2;   // 1 ... 4
  bool shadows = true;
  bool ambient_occlusion = true;
  std::string out;
  bool force = false;
};

// Prints one line saying what was drawn. Bad input: InputError before anything is written.
int render_command(const RenderOptions& options);

}  // namespace packsim::render
