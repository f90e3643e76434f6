// `packsim figures RUN_DIR... [-o DIR]`: the paper's plots from run outputs (render/figures.h),
// each as NAME.dat + NAME.gp + NAME.png in DIR (default RUN_DIR/figures for one run).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace packsim::render {

struct FiguresOptions {
  std::vector<std::string> run_dirs;
  std::optional<std::string> out;  // required for several runs
  std::string size = "900x650";
  bool force = false;
};

// Bad input (exit 2, nothing written): a folder that is no run directory, a malformed file,
// an existing output without --force, several runs without -o. Without gnuplot the data and
// scripts are written and the command fails with exit 1, saying how to get the PNGs.
int figures_command(const FiguresOptions& options);

}  // namespace packsim::render
