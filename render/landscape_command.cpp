#include "render/landscape_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <sstream>

#include "analysis/ideal_lattice.h"
#include "io/atomic_file.h"
#include "render/command_input.h"
#include "render/gnuplot.h"
#include "render/landscape.h"

namespace packsim::render {

namespace fs = std::filesystem;

namespace {

const char* kWhere = "packsim landscape";

std::string num(double x) {
  if (std::isnan(x)) return "NaN";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", x);
  return buf;
}

// The next layer's nodes: empty lattice nodes where a sphere dropped straight onto them
// comes to rest on them touching a particle (resting height at the node's (x, y) within
// 0.1 d of its height, and a particle contact as high), the nodes the bed exposes. For n complete layers these are the nodes of layer n + 1; nodes
// deeper down (covered) or higher up (floating) are left out.
std::vector<Eigen::Vector3d> next_layer_nodes(const Snapshot& bed, const PreparedRun& run, const RestingHeight& heights,
                                              double d_m) {
  double z_top = run.container.bounds_m().lo.z();
  std::vector<Eigen::Vector3d> positions;
  for (const ParticleRecord& p : bed.particles) {
    positions.push_back(p.position_m);
    z_top = std::max(z_top, p.position_m.z());
  }
  // Nodes up to two sizes above the bed, but not past the rim: a particle far above (one that
  // escaped, or a malformed dump) must not grow the node set, which grows as height cubed.
  const double z_nodes = std::min(z_top + 2 * d_m, run.container.rim_height_m());
  const std::optional<IdealLattice> lattice = ideal_lattice(run.spec.container, ParticleShape::Sphere, d_m, z_nodes);
  if (!lattice || lattice->nodes_m.empty()) return {};
  const LatticeFit fit = fit_lattice(positions, *lattice);
  std::vector<char> occupied(lattice->nodes_m.size(), 0);
  for (std::size_t i = 0; i < positions.size(); ++i) {
    if (fit.nearest_node[i] >= 0 && fit.node_distance_d[i] <= 0.15) occupied[fit.nearest_node[i]] = 1;
  }
  std::vector<Eigen::Vector3d> next;
  for (std::size_t k = 0; k < lattice->nodes_m.size(); ++k) {
    if (occupied[k]) continue;
    const Eigen::Vector3d& n = lattice->nodes_m[k];
    // At rest on the node, and held there by a particle too: a node in the wall row far
    // above the bed touches only the sloping wall, where a sphere slides on.
    const std::optional<double> z = heights.at(n.x(), n.y());
    if (z && std::abs(*z - n.z()) <= 0.1 * d_m && heights.on_particles_m(n.x(), n.y()) >= n.z() - 0.1 * d_m) {
      next.push_back(n);
    }
  }
  return next;
}

std::string script(const std::string& stem_name, int width, int height, double d_m, bool nodes) {
  std::ostringstream s;
  s << "# Paper Fig. 3b: resting height of one more sphere (its potential energy / m g) over the bed\n"
    << "# Written by packsim landscape; edit freely and run: gnuplot " << stem_name << ".gp\n"
    << "set terminal pngcairo size " << width << "," << height << " enhanced font 'DejaVu Sans,11'\n"
    << "set output '" << stem_name << ".png'\n"
    << "set datafile separator ','\n"
    << "d = " << num(d_m) << "  # diameter of the new sphere, m\n"
    << "set view map\nset size ratio -1\nset autoscale xfix\nset autoscale yfix\n"
    << "set xlabel 'x / d'\nset ylabel 'y / d'\nset cblabel 'resting height z / d  (potential energy / m g d)'\n"
    << "# Low (blue) to high (red), as the paper's Fig. 3b.\n"
    << "set palette defined (0 '#3b4cc0', 0.5 '#f0f0f0', 1 '#b40426')\n"
    << "set contour base\nset cntrparam levels auto 24\nunset clabel\n"
    << "set pm3d map\n"
    << "unset key\n"
    << "set title 'Potential energy of one more sphere" << (nodes ? " (dots: local minima, circles: next-layer lattice nodes)" : " (dots: local minima)") << "'\n"
    << "splot '" << stem_name << ".csv' skip 1 using ($1/d):($2/d):($3/d) with pm3d notitle, \\\n"
    << "      '" << stem_name << ".csv' skip 1 using ($1/d):($2/d):($3/d) with lines nosurface lc rgb '#505050' lw 0.5 notitle";
  if (nodes) {
    s << ", \\\n      '" << stem_name
      << "_nodes.csv' skip 1 using ($1/d):($2/d):($3/d) with points pt 6 ps 1.8 lw 1.5 lc rgb 'black' nocontour title 'next-layer lattice nodes'";
  }
  s << ", \\\n      '" << stem_name
    << "_minima.csv' skip 1 using ($1/d):($2/d):($3/d) with points pt 7 ps 0.8 lc rgb 'white' nocontour notitle, \\\n"
    << "      '" << stem_name
    << "_minima.csv' skip 1 using ($1/d):($2/d):($3/d) with points pt 6 ps 0.8 lc rgb 'black' nocontour title 'local minima'\n";
  return s.str();
}

}  // namespace

std::string write_landscape_files(const Snapshot& bed, const PreparedRun& run, double step_d, const std::string& fit,
                                  const std::string& stem, int width, int height) {
  const double d = run.spec.particles.diameter_m;

  // The window: the bed's footprint and a diameter around it, or the container's.
  const Aabb& box = run.container.bounds_m();
  Eigen::Vector2d lo = box.lo.head<2>(), hi = box.hi.head<2>();
  if (fit == "particles" && !bed.particles.empty()) {
    lo = Eigen::Vector2d::Constant(1e300);
    hi = -lo;
    for (const ParticleRecord& p : bed.particles) {
      lo = lo.cwiseMin(p.position_m.head<2>());
      hi = hi.cwiseMax(p.position_m.head<2>());
    }
    lo = (lo - Eigen::Vector2d::Constant(1.5 * d)).cwiseMax(box.lo.head<2>());
    hi = (hi + Eigen::Vector2d::Constant(1.5 * d)).cwiseMin(box.hi.head<2>());
  }
  const RestingHeight heights(bed, run.container, d / 2);
  const LandscapeGrid grid = sample_landscape(heights, lo, hi, step_d * d);
  const std::vector<Eigen::Vector3d> minima = landscape_minima(heights, grid, 0.2 * d);
  const std::vector<Eigen::Vector3d> nodes = next_layer_nodes(bed, run, heights, d);

  // The grid as CSV, a blank line after each row of constant y (gnuplot's grid format; CSV
  // readers skip blank lines).
  std::ostringstream csv;
  csv << "x_m,y_m,z_rest_m\n";
  for (int j = 0; j < grid.ny; ++j) {
    for (int i = 0; i < grid.nx; ++i) {
      csv << num(grid.x0_m + i * grid.step_m) << "," << num(grid.y0_m + j * grid.step_m) << "," << num(grid.at(i, j)) << "\n";
    }
    csv << "\n";
  }
  std::ostringstream minima_csv, nodes_csv;
  minima_csv << "x_m,y_m,z_rest_m,nearest_node_d\n";
  int on_node = 0;
  for (const Eigen::Vector3d& m : minima) {
    double nearest = std::numeric_limits<double>::quiet_NaN();
    for (const Eigen::Vector3d& n : nodes) {
      const double dist = (m - n).norm() / d;
      if (!(dist >= nearest)) nearest = dist;
    }
    on_node += nearest <= 0.02;
    minima_csv << num(m.x()) << "," << num(m.y()) << "," << num(m.z()) << "," << num(nearest) << "\n";
  }
  nodes_csv << "x_m,y_m,z_m\n";
  for (const Eigen::Vector3d& n : nodes) nodes_csv << num(n.x()) << "," << num(n.y()) << "," << num(n.z()) << "\n";

  write_file_atomically(stem + ".csv", csv.str());
  write_file_atomically(stem + "_minima.csv", minima_csv.str());
  write_file_atomically(stem + "_nodes.csv", nodes_csv.str());
  write_file_atomically(stem + ".gp", script(fs::path(stem).filename().string(), width, height, d, !nodes.empty()));
  char line[300];
  std::snprintf(line, sizeof line, "landscape of a %.6g m sphere over %zu particles: %d x %d points (step %.3g d), %zu local minima",
                d, bed.particles.size(), grid.nx, grid.ny, step_d, minima.size());
  std::string summary = line;
  if (!nodes.empty()) {
    std::snprintf(line, sizeof line, ", %d within 0.02 d of the %zu next-layer nodes", on_node, nodes.size());
    summary += line;
  }
  return summary;

}

namespace {

// The bed a sphere can land on: the particles whose centres lie within the container's
// bounds (an escaped particle far away would stretch every grid over empty space).
Snapshot inside_container(const Snapshot& packing, const PreparedRun& run) {
  const Aabb& box = run.container.bounds_m();
  const Eigen::Vector3d margin = Eigen::Vector3d::Constant(run.spec.particles.diameter_m);
  Snapshot bed = packing;
  bed.particles.clear();
  for (const ParticleRecord& p : packing.particles) {
    const bool inside = (p.position_m.array() >= (box.lo - margin).array()).all() &&
                        (p.position_m.array() <= (box.hi + margin).array()).all();
    if (inside) bed.particles.push_back(p);
  }
  return bed;
}

}  // namespace

int landscape_command(const LandscapeOptions& options) {
  // Inputs first; nothing is written before they are all good.
  int width = 0, height = 0;
  parse_size(options.size, "--size", width, height);
  if (!(options.step_d >= 0.002 && options.step_d <= 0.5)) {
    bad_input(kWhere, "--step must be 0.002 ... 0.5 diameters (got " + num(options.step_d) + ")");
  }
  if (options.fit != "particles" && options.fit != "all") {
    bad_input(kWhere, "--fit: expected particles or all (got '" + options.fit + "')");
  }
  if (options.out.size() < 5 || options.out.substr(options.out.size() - 4) != ".png") {
    bad_input("-o", "expected a file name ending in .png (got '" + options.out + "')");
  }
  const std::string stem = options.out.substr(0, options.out.size() - 4);
  const std::string stem_name = fs::path(stem).filename().string();
  const std::string folder = fs::path(options.out).parent_path().empty() ? "." : fs::path(options.out).parent_path().string();
  for (const std::string& f : {stem + ".png", stem + ".csv", stem + "_minima.csv", stem + "_nodes.csv", stem + ".gp"}) {
    check_output_file(f, options.force, "-o");
  }
  const DumpFrame frame = read_dump_frame(options.dump_path, options.frame);
  std::string scenario_used;
  const std::optional<PreparedRun> run = scenario_for_dump(options.dump_path, options.scenario_path, options.sets, &scenario_used);
  if (!run) bad_input(kWhere, "needs the container: give --scenario (or keep scenario.resolved.toml beside the dump)");
  if (run->spec.particles.shape != ParticleShape::Sphere) {
    bad_input(kWhere, "the landscape is for spheres (the scenario has particles.shape = \"cube\")");
  }
  if (!run->container.is_convex()) {
    bad_input(kWhere, "the landscape needs a convex container, whose walls are planes (got container.kind = \"mesh\")");
  }
  const Snapshot bed = inside_container(frame.snapshot, *run);
  if (bed.particles.size() < frame.snapshot.particles.size()) {
    std::printf("left out %zu particle(s) whose centre lies outside the container's bounds\n",
                frame.snapshot.particles.size() - bed.particles.size());
  }
  const std::string summary = write_landscape_files(bed, *run, options.step_d, options.fit, stem, width, height);
  std::printf("%s\nwrote %s.csv %s_minima.csv %s_nodes.csv %s.gp\n", summary.c_str(), stem.c_str(), stem.c_str(),
              stem.c_str(), stem.c_str());
  const std::string gnuplot = find_program("gnuplot");
  if (gnuplot.empty()) {
    std::fprintf(stderr, "packsim landscape: error: gnuplot is not installed (Debian: gnuplot-nox); run gnuplot %s.gp in %s\n",
                 stem_name.c_str(), folder.c_str());
    return 1;
  }
  const std::string error = run_gnuplot(gnuplot, folder, stem_name + ".gp");
  if (!error.empty()) {
    fs::remove(stem + ".png");
    std::fprintf(stderr, "packsim landscape: error: %s\n", error.c_str());
    return 1;
  }
  std::printf("wrote %s\n", options.out.c_str());
  return 0;
}

}  // namespace packsim::render
