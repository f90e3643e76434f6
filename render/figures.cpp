#include "render/figures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "analysis/hsp_formulas.h"

namespace packsim::render {

namespace {

// 17 significant digits: the data files hold the values exactly, for tests and for reuse.
std::string num(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

// A gnuplot string literal (single quotes; a quote is doubled).
std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

std::string header(const Figure& f, const FigureSize& size, const std::string& title) {
  std::ostringstream s;
  s << "# " << title << "\n"
    << "# Written by packsim figures; edit freely and run: gnuplot " << f.name << ".gp\n"
    << "set terminal pngcairo size " << size.width_px << "," << size.height_px
    << " enhanced font 'DejaVu Sans,11' linewidth 1.5\n"
    << "set output '" << f.name << ".png'\n"
    << "set datafile separator whitespace\n"
    << "set key top left box opaque\n"
    << "set grid lc rgb '#dddddd'\n";
  return s.str();
}

// Okabe-Ito colours for series, as the renderer's type palette.
const char* series_color(std::size_t i) {
  static const char* kColors[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#F0E442"};
  return kColors[i % 7];
}

}  // namespace

std::vector<std::pair<int, double>> settled_eg(const CsvTable& timeseries) {
  const std::vector<double> n = timeseries.column("particles"), eg = timeseries.column("eg");
  std::vector<std::pair<int, double>> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const bool last_of_count = i + 1 == n.size() || n[i + 1] != n[i];
    if (last_of_count && n[i] > 0) out.emplace_back(static_cast<int>(std::lround(n[i])), eg[i]);
  }
  return out;
}

std::optional<Figure> eg_figure(const std::vector<RunOutputs>& runs, const FigureSize& size) {
  std::vector<const RunOutputs*> with;
  for (const RunOutputs& r : runs) {
    if (r.timeseries) with.push_back(&r);
  }
  if (with.empty()) return std::nullopt;
  Figure f;
  f.name = "eg_vs_n";
  // The closed forms hold for spheres in the HSP (tetra1) with z from the apex.
  const bool hsp = std::all_of(with.begin(), with.end(), [](const RunOutputs* r) { return r->container_kind == "tetra1"; });
  int n_max = 1;
  std::ostringstream d;
  d << "# E_g = sum z_i / d (paper Eq. 6) against the particle number N\n";
  int block = 0;
  std::ostringstream plot_a, plot_b;
  if (hsp) {
    for (const RunOutputs* r : with) {
      for (const auto& [n, eg] : settled_eg(*r->timeseries)) n_max = std::max(n_max, n);
    }
    d << "# block " << block++ << ": bounds for the HSP. columns: N E_g,min (Eqs. 8-9) E_g,max (Eq. 7)\n";
    for (int n = 1; n <= n_max; ++n) d << n << " " << num(eg_lower(n)) << " " << num(eg_upper(n)) << "\n";
    d << "\n\n";
    plot_a << "'eg_vs_n.dat' index 0 using 1:3 with lines lc rgb '#999999' dt 2 title 'upper bound (Eq. 7)', "
           << "'eg_vs_n.dat' index 0 using 1:2 with lines lc rgb '#000000' title 'lower bound (Eqs. 8, 9)'";
  } else {
    f.note = "no bounds: Eqs. 7-9 hold for the HSP (tetra1) only";
  }
  for (std::size_t i = 0; i < with.size(); ++i) {
    const RunOutputs& r = *with[i];
    const int settled_block = block++;
    d << "# block " << settled_block << ": run " << r.name << ", settled after each batch. columns: N E_g"
      << (hsp ? " E_g-E_g,min" : "") << "\n";
    for (const auto& [n, eg] : settled_eg(*r.timeseries)) {
      d << n << " " << num(eg);
      if (hsp) d << " " << num(eg - eg_lower(n));
      d << "\n";
    }
    d << "\n\n";
    const int all_block = block++;
    d << "# block " << all_block << ": run " << r.name << ", every time-series row (falling particles included). columns: N E_g\n";
    const std::vector<double> n = r.timeseries->column("particles"), eg = r.timeseries->column("eg");
    for (std::size_t k = 0; k < n.size(); ++k) d << num(n[k]) << " " << num(eg[k]) << "\n";
    d << "\n\n";
    const std::string title = quoted(r.name);
    plot_a << (plot_a.tellp() > 0 ? ", " : "") << "'eg_vs_n.dat' index " << all_block
           << " using 1:2 with lines lc rgb '#cccccc' notitle, "
           << "'eg_vs_n.dat' index " << settled_block << " using 1:2 with points pt 7 ps 0.5 lc rgb '"
           << series_color(i) << "' title " << title;
    if (hsp) {
      plot_b << (plot_b.tellp() > 0 ? ", " : "") << "'eg_vs_n.dat' index " << settled_block
             << " using 1:3 with linespoints pt 7 ps 0.5 lc rgb '" << series_color(i) << "' title " << title;
    }
  }
  f.data = d.str();
  std::ostringstream s;
  s << header(f, size, "Fig. 4: potential energy E_g against particle number N");
  s << "set xlabel 'N (particles)'\n";
  if (hsp) {
    // One left margin for both panels, so their N axes line up.
    s << "set multiplot layout 2,1\nset lmargin 11\n"
      << "set ylabel 'E_g = {/Symbol S} z_i / d'\nset logscale y\n"
      << "set title 'E_g between the bounds of the HSP (grey: falling particles)'\n"
      << "plot " << plot_a.str() << "\n"
      << "unset logscale y\nset ylabel 'E_g - E_{g,min}'\n"
      << "set title 'Above the ground state (0: ideal FCC with a smooth top layer)'\n"
      << "plot " << plot_b.str() << "\n"
      << "unset multiplot\n";
  } else {
    s << "set ylabel 'E_g = {/Symbol S} z_i / d'\nset title 'E_g against N (grey: falling particles)'\n"
      << "plot " << plot_a.str() << "\n";
  }
  f.script = s.str();
  return f;
}

std::optional<Figure> fcc_height_figure(const std::vector<RunOutputs>& runs, const FigureSize& size) {
  Figure f;
  f.name = "fcc_vs_height";
  std::ostringstream d, plot;
  d << "# FCC particles over all particles below height h, wall-touching particles left out (paper Fig. A2b)\n";
  int block = 0;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const RunOutputs& r = runs[i];
    if (!r.fcc_vs_height) continue;
    const std::vector<double> h = r.fcc_vs_height->column("h_d"), fcc = r.fcc_vs_height->column("fcc_fraction_below"),
                              below = r.fcc_vs_height->column("particles_below");
    // A bed whose every particle touches a wall counts none: nothing to plot.
    if (std::none_of(below.begin(), below.end(), [](double b) { return b > 0; })) continue;
    d << "# block " << block << ": run " << r.name << ". columns: h/d  FCC fraction below h (%)  particles below h\n";
    for (std::size_t k = 0; k < h.size(); ++k) {
      if (below[k] > 0) d << num(h[k]) << " " << num(100 * fcc[k]) << " " << num(below[k]) << "\n";
    }
    d << "\n\n";
    plot << (block ? ", " : "") << "'fcc_vs_height.dat' index " << block << " using 1:2 with linespoints pt 7 ps 0.6 lc rgb '"
         << series_color(i) << "' title " << quoted(r.name);
    ++block;
  }
  if (block == 0) return std::nullopt;
  f.data = d.str();
  f.script = header(f, size, "Fig. A2b: fraction of FCC particles below height h") +
             "set xlabel 'h / d'\nset ylabel 'FCC particles below h (%)'\nset yrange [0:105]\nset key bottom right\n"
             "set title 'FCC fraction from the bottom to height h (wall particles left out)'\nplot " +
             plot.str() + "\n";
  return f;
}

std::optional<Figure> efficiency_figure(const std::vector<RunOutputs>& runs, const FigureSize& size) {
  Figure f;
  f.name = "efficiency";
  std::ostringstream d, plot;
  d << "# Packing efficiency e(n) = rho(n) / rho_ideal(n), paper Eqs. 4-5 (HSP)\n";
  int block = 0;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const RunOutputs& r = runs[i];
    if (!r.efficiency) continue;
    d << "# block " << block << ": run " << r.name
      << ". columns: n e(n) e_deep(n) (e_deep allows for the layer above: docs/analysis.md) rho(n) rho_ideal(n)\n";
    const std::vector<double> n = r.efficiency->column("n"), e = r.efficiency->column("e"),
                              deep = r.efficiency->column("e_deep"), rho = r.efficiency->column("rho"),
                              ideal = r.efficiency->column("rho_ideal");
    for (std::size_t k = 0; k < n.size(); ++k) {
      d << num(n[k]) << " " << num(e[k]) << " " << num(deep[k]) << " " << num(rho[k]) << " " << num(ideal[k]) << "\n";
    }
    d << "\n\n";
    plot << (block ? ", " : "") << "'efficiency.dat' index " << block << " using 1:2 with linespoints pt 7 ps 0.6 lc rgb '"
         << series_color(i) << "' title " << quoted(r.name + ": e(n)") << ", 'efficiency.dat' index " << block
         << " using 1:3 with linespoints pt 6 ps 0.6 dt 2 lc rgb '" << series_color(i) << "' title "
         << quoted(r.name + ": e_{deep}(n)");
    ++block;
  }
  if (block == 0) return std::nullopt;
  f.data = d.str();
  f.script = header(f, size, "Fig. A3b: packing efficiency e(n)") +
             "set xlabel 'n (layers)'\nset ylabel 'e(n) = {/Symbol r}(n) / {/Symbol r}_{ideal}(n)'\nset key top right\n"
             "set title 'Packing efficiency (1: the ideal FCC packing of n layers)'\n"
             "plot 1 with lines lc rgb '#000000' dt 3 title 'ideal', " +
             plot.str() + "\n";
  return f;
}

std::optional<Figure> defects_figure(const std::vector<RunOutputs>& runs, const FigureSize& size) {
  std::map<int, std::vector<double>> by_batch;
  std::ostringstream points;
  for (const RunOutputs& r : runs) {
    const std::optional<double> defects = analysis_number(r, "defect_percent");
    if (!defects) continue;
    by_batch[r.batch].push_back(*defects);
    points << r.batch << " " << num(*defects) << " " << r.seed << " " << quoted(r.name) << "\n";
  }
  if (by_batch.empty()) return std::nullopt;
  Figure f;
  f.name = "defects_vs_nb";
  std::ostringstream d;
  d << "# Defect percentage (vacant covered nodes / N x 100, paper Fig. A4b) against the batch size N_B\n"
    << "# block 0: one row per run. columns: N_B defect% seed run\n"
    << points.str() << "\n\n"
    << "# block 1: mean over the runs of each N_B. columns: N_B mean_defect% runs\n";
  for (const auto& [nb, values] : by_batch) {
    double sum = 0;
    for (double v : values) sum += v;
    d << nb << " " << num(sum / values.size()) << " " << values.size() << "\n";
  }
  f.data = d.str();
  f.script = header(f, size, "Fig. A4b: defect percentage against N_B") +
             "set xlabel 'N_B (particles per batch)'\nset ylabel 'defects (%)'\nset key top left\n"
             "set offsets 0.5, 0.5, 0, 0\nset yrange [0:*]\n"
             "set title 'Point defects against batch size, one point per seed'\n"
             "plot 'defects_vs_nb.dat' index 0 using 1:2 with points pt 7 ps 0.8 lc rgb '#0072B2' title 'one run (seed)', "
             "'defects_vs_nb.dat' index 1 using 1:2 with linespoints pt 5 ps 0.8 lc rgb '#D55E00' title 'mean per N_B'\n";
  return f;
}

}  // namespace packsim::render
