#include "render/report_command.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/atomic_file.h"
#include "render/base64.h"
#include "render/colors.h"
#include "render/command_input.h"
#include "render/figures.h"
#include "render/gnuplot.h"
#include "render/landscape_command.h"
#include "render/renderer.h"
#include "render/run_outputs.h"
#include "render/scene.h"

namespace packsim::render {

namespace fs = std::filesystem;

namespace {

// Text for element content (`attribute`: for a quoted attribute value too).
std::string escape(const std::string& s, bool attribute = false) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += attribute ? "&quot;" : "\""; break;
      default: out += c;
    }
  }
  return out;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string fmt(const char* format, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, x);
  return buf;
}

// A folder under the system temp dir, removed with its files when the object dies.
struct ScratchDir {
  std::string path;
  ScratchDir() {
    std::string pattern = (fs::temp_directory_path() / "packsim-report-XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw std::runtime_error("cannot make a temporary folder");
    path = pattern;
  }
  ~ScratchDir() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
};

struct Picture {
  std::string caption;
  std::string png;  // bytes
};

std::string img(const Picture& p) {
  return "<figure><img alt=\"" + escape(p.caption, true) + "\" src=\"data:image/png;base64," + base64_encode(p.png) +
         "\"><figcaption>" + escape(p.caption) + "</figcaption></figure>\n";
}

// One row of the analysis table: the measure, this run's value, the paper's.
struct Row {
  std::string measure, value, paper;
};

std::vector<Row> analysis_rows(const RunOutputs& run) {
  std::vector<Row> rows;
  auto number = [&](const char* key) { return analysis_number(run, key); };
  const nlohmann::json& a = run.summary.value("analysis", nlohmann::json::object());
  const bool spheres = a.value("shape", "sphere") == "sphere";
  if (spheres) {
    if (auto f = number("interior_fcc_fraction")) {
      rows.push_back({"interior particles in FCC (a-CNA)", fmt("%.1f %%", 100 * *f) + " of " + std::to_string(a.value("interior_count", 0)),
                      "100 % (Fig. A2b, 15 000 spheres, N<sub>B</sub> = 1)"});
    }
    if (auto f = number("lattice_within_0_05d")) {
      rows.push_back({"particles within 0.05 d of a lattice node", fmt("%.1f %%", 100 * *f), "a perfect crystal (Fig. 1)"});
    }
    if (auto v = number("vacancies")) {
      rows.push_back({"vacancies (defect percentage)", fmt("%.0f", *v) + " (" + fmt("%.3g %%", number("defect_percent").value_or(0)) + ")",
                      "0 for N<sub>B</sub> = 1; &lt; 0.1 % for N<sub>B</sub> = 5 (Fig. A4b); &lt; 0.2 % for other materials (Fig. A5)"});
    }
    if (auto e = number("packing_efficiency")) {
      std::string v = fmt("%.4f", *e);
      if (auto deep = number("packing_efficiency_deep")) v += " (allowing for the layer above: " + fmt("%.4f", *deep) + ")";
      rows.push_back({"packing efficiency e(n) of the top complete layer", v, "1, \"literally 100 %\" (Fig. A3b)"});
    }
    if (a.contains("interior_local_packing_fraction") && a["interior_local_packing_fraction"].is_object()) {
      const auto& l = a["interior_local_packing_fraction"];
      rows.push_back({"interior local packing fraction (Voronoi)",
                      fmt("%.4f", l.value("mean", 0.0)) + " &plusmn; " + fmt("%.4f", l.value("sd", 0.0)),
                      "0.740 &plusmn; 0.005 (Appendix 3; FCC: &pi;/(3&radic;2) = 0.7405)"});
    }
  } else {
    if (auto f = number("aligned_fraction_5deg")) {
      rows.push_back({"cubes aligned within 5&deg; / 10&deg;",
                      fmt("%.1f %%", 100 * *f) + " / " + fmt("%.1f %%", 100 * number("aligned_fraction_10deg").value_or(0)),
                      "a single crystal of dice (Fig. 5)"});
    }
    if (auto f = number("on_node_fraction")) rows.push_back({"cubes on a lattice node", fmt("%.1f %%", 100 * *f), "all (Fig. 5)"});
    if (auto p = number("cubatic_p4")) rows.push_back({"cubatic order P4", fmt("%.3f", *p), "1 for perfect alignment"});
  }
  if (auto eg = number("eg")) {
    std::string v = fmt("%.6g", *eg);
    if (auto lo = number("eg_lower")) v += " (bounds " + fmt("%.6g", *lo) + " &hellip; " + fmt("%.6g", number("eg_upper").value_or(0)) + ")";
    std::string paper = "&mdash;";
    if (auto f = number("eg_fraction")) {
      v += ", " + fmt("%.3g", *f) + " of the way up";
      paper = "near the lower bound, the ground state (Fig. 4, Eqs. 7&ndash;9)";
    }
    rows.push_back({"E<sub>g</sub> = &Sigma; z<sub>i</sub>/d", v, paper});
  }
  if (auto m = number("max_overlap_d")) {
    rows.push_back({"deepest overlap (particles / wall)", fmt("%.3g d", *m) + " / " + fmt("%.3g d", number("max_wall_overlap_d").value_or(0)),
                    "&mdash; (rigid contacts)"});
  }
  return rows;
}

// The run's numbers that summary.json holds at the top level.
std::vector<std::pair<std::string, std::string>> run_rows(const RunOutputs& run) {
  const nlohmann::json& s = run.summary;
  std::vector<std::pair<std::string, std::string>> rows;
  auto text = [&](const char* key) -> std::string {
    if (!s.contains(key)) return "&mdash;";
    const nlohmann::json& v = s[key];
    if (v.is_string()) return escape(v.get<std::string>());
    if (v.is_array()) {
      std::string out;
      for (const auto& x : v) out += (out.empty() ? "" : ", ") + escape(x.is_string() ? x.get<std::string>() : x.dump());
      return out.empty() ? "none" : out;
    }
    if (v.is_number_float()) return fmt("%.6g", v.get<double>());
    return escape(v.dump());
  };
  rows.push_back({"status", text("status")});
  rows.push_back({"particles", text("particles") + " of " + text("particles_requested")});
  rows.push_back({"simulated time (s)", text("simulated_seconds") + " (" + text("skipped_seconds") + " skipped while idle)"});
  rows.push_back({"steps", text("steps")});
  rows.push_back({"wall time (s)", text("wall_seconds")});
  rows.push_back({"seed", text("seed")});
  rows.push_back({"N<sub>B</sub> (feed.batch)", std::to_string(run.batch)});
  rows.push_back({"effects", text("effects")});
  rows.push_back({"program", text("program") + " " + text("version") + ", Bullet " + text("bullet_version") + " " + text("bullet_precision")});
  return rows;
}

const char* kStyle =
    "body{font-family:sans-serif;max-width:1100px;margin:2em auto;color:#222;line-height:1.4}"
    "h1{font-size:1.6em}h2{font-size:1.25em;border-bottom:1px solid #ccc;padding-bottom:.2em;margin-top:2em}"
    "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #ccc;padding:.3em .6em;text-align:left;vertical-align:top}"
    "th{background:#f3f3f3}pre{background:#f7f7f7;padding:1em;overflow-x:auto;font-size:.85em}"
    "figure{display:inline-block;margin:.5em;vertical-align:top}img{max-width:100%;border:1px solid #ddd}"
    "figcaption{font-size:.9em;color:#555;max-width:520px}.note{color:#a33}";

}  // namespace

int report_command(const ReportOptions& options) {
  const RunOutputs run = read_run_outputs(options.run_dir);
  const std::string out = options.out ? *options.out : options.run_dir + "/report.html";
  check_output_file(out, options.force, "-o", ".html");
  const std::string dump = options.run_dir + "/packing.dump";
  const DumpFrame frame = read_dump_frame(dump);
  const std::optional<PreparedRun> prepared = scenario_for_dump(dump, std::nullopt, {});
  const std::string resolved = read_file(options.run_dir + "/scenario.resolved.toml");
  std::vector<std::string> notes;

  // Renders of the packing: the whole container, a close-up, the top, and a cut-away through
  // the bed's middle facing the iso camera (for spheres, to see inside the crystal).
  std::vector<Picture> snapshots;
  {
    Renderer renderer;
    const ParticleColors colors = particle_colors(frame, ColorChoice{});
    const PreparedRun* r = prepared ? &*prepared : nullptr;
    auto draw = [&](const char* view, Fit fit, const std::optional<ClipPlane>& clip, const std::string& caption) {
      const Scene scene = build_scene_for_run(frame.snapshot, colors.rgb, r, clip, fit);
      const Camera camera = frame_camera(parse_view(view), scene.extent, 800, 600);
      snapshots.push_back({caption, encode_png(renderer.render(scene, camera))});
    };
    draw("iso", Fit::All, std::nullopt, "The packing in its container (iso view). Colour: " + colors.legend);
    draw("iso", Fit::Particles, std::nullopt, "Close-up of the bed (iso view)");
    draw("top", Fit::Particles, std::nullopt, "Top view: image right = +x, up = +y");
    if (!frame.snapshot.particles.empty() && frame.snapshot.particles.front().radius_m > 0) {
      Eigen::Vector3d centre = Eigen::Vector3d::Zero();
      for (const auto& p : frame.snapshot.particles) centre += p.position_m;
      centre /= double(frame.snapshot.particles.size());
      const ViewSpec iso = parse_view("iso");
      const double az = iso.azimuth_deg * 3.14159265358979323846 / 180;
      const Eigen::Vector3d towards_camera(std::cos(az), std::sin(az), 0);
      draw("iso", Fit::Particles, ClipPlane{towards_camera, towards_camera.dot(centre)},
           "Cut-away: the half of the bed nearer the camera removed (particles whose centre lies beyond the vertical "
           "plane through the bed's centroid)");
    }
  }

  // Plots with gnuplot, made in a scratch folder and embedded.
  std::vector<Picture> plots;
  const std::string gnuplot = find_program("gnuplot");
  if (gnuplot.empty()) {
    notes.push_back("gnuplot is not installed (Debian: gnuplot-nox): the page has no plots.");
  } else {
    ScratchDir scratch;
    const FigureSize size{760, 560};
    const std::vector<RunOutputs> runs{run};
    const std::pair<std::optional<Figure>, const char*> figures[] = {
        {eg_figure(runs, size), "Fig. 4: E_g against N with the bounds of Eqs. 7-9"},
        {fcc_height_figure(runs, size), "Fig. A2b: FCC fraction below height h"},
        {efficiency_figure(runs, size), "Fig. A3b: packing efficiency e(n)"}};
    for (const auto& [figure, caption] : figures) {
      if (!figure) continue;
      write_file_atomically(scratch.path + "/" + figure->name + ".dat", figure->data);
      write_file_atomically(scratch.path + "/" + figure->name + ".gp", figure->script);
      const std::string error = run_gnuplot(gnuplot, scratch.path, figure->name + ".gp");
      if (error.empty()) plots.push_back({caption, read_file(scratch.path + "/" + figure->name + ".png")});
      else notes.push_back(error);
    }
    const bool spheres = prepared && prepared->spec.particles.shape == ParticleShape::Sphere;
    if (spheres && prepared->container.is_convex() && !frame.snapshot.particles.empty()) {
      const std::string summary =
          write_landscape_files(frame.snapshot, *prepared, 0.05, "particles", scratch.path + "/landscape", 760, 680);
      const std::string error = run_gnuplot(gnuplot, scratch.path, "landscape.gp");
      if (error.empty()) {
        plots.push_back({"Fig. 3b: potential energy of one more sphere over the bed; " + summary,
                         read_file(scratch.path + "/landscape.png")});
      } else {
        notes.push_back(error);
      }
    }
  }
  // The page.
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>packsim report: "
    << escape(run.name) << "</title>\n<style>" << kStyle << "</style>\n</head>\n<body>\n";
  h << "<h1>packsim run " << escape(run.name) << "</h1>\n";
  h << "<p>" << escape(std::to_string(frame.snapshot.particles.size())) << " particles in " << escape(run.container_kind)
    << ". Paper: <i>Self-assembly near Ground State: Randomly Pack Granular Spheres and Cubes into Crystal</i> "
       "(Amirifar, Dong, Yu).</p>\n";
  for (const std::string& n : notes) h << "<p class=\"note\">" << escape(n) << "</p>\n";
  h << "<h2>Run</h2>\n<table>\n";
  for (const auto& [k, v] : run_rows(run)) h << "<tr><th>" << k << "</th><td>" << v << "</td></tr>\n";
  h << "</table>\n";
  const std::vector<Row> rows = analysis_rows(run);
  if (!rows.empty()) {
    h << "<h2>Analysis and the paper</h2>\n<table>\n<tr><th>measure</th><th>this run</th><th>paper</th></tr>\n";
    for (const Row& r : rows) h << "<tr><td>" << r.measure << "</td><td>" << r.value << "</td><td>" << r.paper << "</td></tr>\n";
    h << "</table>\n";
  }
  h << "<h2>Snapshots</h2>\n";
  for (const Picture& p : snapshots) h << img(p);
  if (!plots.empty()) {
    h << "<h2>Figures</h2>\n";
    for (const Picture& p : plots) h << img(p);
  }
  h << "<h2>Scenario as run</h2>\n<pre>" << escape(resolved) << "</pre>\n";
  h << "</body>\n</html>\n";
  write_file_atomically(out, h.str());
  std::printf("wrote %s: %zu renders, %zu plots%s\n", out.c_str(), snapshots.size(), plots.size(),
              notes.empty() ? "" : " (see the notes on the page)");
  return 0;
}

}  // namespace packsim::render
