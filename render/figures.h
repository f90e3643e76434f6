// The paper's plots from run outputs, as gnuplot data files and scripts (the PNG is made by
// running the script, so a user can edit the script and run `gnuplot NAME.gp` again):
//   eg_vs_n        Fig. 4   E_g = sum z/d against N, the settled value after each batch, with
//                           the bounds of Eqs. 7 (upper) and 8-9 (lower) for the HSP; and
//                           E_g - E_g,min, how far above the ground state each packing sits
//   fcc_vs_height  Fig. A2b FCC particles over all particles below h, wall particles left out
//   efficiency     Fig. A3b packing efficiency e(n) = rho(n) / rho_ideal(n) (Eqs. 4-5)
//   defects_vs_nb  Fig. A4b defect percentage against N_B, one point per run (seed), and the
//                           mean per N_B
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "render/run_outputs.h"

namespace packsim::render {

struct Figure {
  std::string name;    // file stem: NAME.dat, NAME.gp, NAME.png
  std::string data;    // gnuplot data: '#' comments, blocks separated by two blank lines
  std::string script;  // reads NAME.dat, writes NAME.png, in the folder it runs in
  std::string note;    // what a reader should know (bounds left out, runs skipped)
};

struct FigureSize {
  int width_px = 900;
  int height_px = 650;
};

// Each is empty when no run has what it needs (e.g. cubes have no fcc_vs_height.csv).
std::optional<Figure> eg_figure(const std::vector<RunOutputs>& runs, const FigureSize& size);
std::optional<Figure> fcc_height_figure(const std::vector<RunOutputs>& runs, const FigureSize& size);
std::optional<Figure> efficiency_figure(const std::vector<RunOutputs>& runs, const FigureSize& size);
std::optional<Figure> defects_figure(const std::vector<RunOutputs>& runs, const FigureSize& size);

// (N, E_g) of the settled packing after each batch: the last time-series row before the
// particle count rises, and the final row.
std::vector<std::pair<int, double>> settled_eg(const CsvTable& timeseries);

}  // namespace packsim::render
