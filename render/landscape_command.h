// `packsim landscape PACKING.dump -o landscape.png`: the paper's Fig. 3b for a packing. Writes
// STEM.png (contour map, gnuplot), STEM.csv (the grid), STEM_minima.csv, STEM_nodes.csv (the
// next layer's nodes, for a container with a known lattice) and STEM.gp (editable script).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace packsim::render {

struct LandscapeOptions {
  std::string dump_path;
  std::optional<std::string> scenario_path;  // default: scenario.resolved.toml beside the dump
  std::vector<std::string> sets;
  int frame = -1;
  double step_d = 0.05;        // grid spacing, in new-sphere diameters (minima are refined below it)
  std::string fit = "particles";  // particles: the bed's footprint and 1 d around; all: the container's
  std::string size = "900x800";
  std::string out;             // STEM.png
  bool force = false;
};

int landscape_command(const LandscapeOptions& options);

}  // namespace packsim::render
