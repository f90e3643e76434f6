// `packsim landscape PACKING.dump -o landscape.png`: the paper's Fig. 3b for a packing. Writes
// STEM.png (contour map, gnuplot), STEM.csv (the grid), STEM_minima.csv, STEM_nodes.csv (the
// next layer's nodes, for a container with a known lattice) and STEM.gp (editable script).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "io/snapshot.h"
#include "run/prepare_run.h"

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

// Computes the landscape of `bed` (spheres, convex container) and writes STEM.csv,
// STEM_minima.csv, STEM_nodes.csv and STEM.gp (which draws STEM.png when gnuplot runs it in
// STEM's folder); returns the one-line summary. `fit`: "particles" or "all".
std::string write_landscape_files(const Snapshot& bed, const PreparedRun& run, double step_d, const std::string& fit,
                                  const std::string& stem, int width, int height);

}  // namespace packsim::render
