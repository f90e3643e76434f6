#include "render/figures_command.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "io/atomic_file.h"
#include "render/command_input.h"
#include "render/figures.h"
#include "render/gnuplot.h"

namespace packsim::render {

namespace fs = std::filesystem;

int figures_command(const FiguresOptions& options) {
  const char* where = "packsim figures";
  if (options.run_dirs.empty()) bad_input(where, "expected at least one run directory");
  if (options.run_dirs.size() > 1 && !options.out) {
    bad_input(where, "several run directories: give -o DIR for the figures (got " +
                         std::to_string(options.run_dirs.size()) + " runs and no -o)");
  }
  FigureSize size;
  parse_size(options.size, "--size", size.width_px, size.height_px);
  std::vector<RunOutputs> runs;
  for (const std::string& dir : options.run_dirs) runs.push_back(read_run_outputs(dir));
  const std::string out = options.out ? *options.out : options.run_dirs.front() + "/figures";

  std::vector<Figure> figures;
  std::vector<std::string> skipped;
  auto add = [&](std::optional<Figure> f, const char* name, const char* needs) {
    if (f) figures.push_back(std::move(*f));
    else skipped.push_back(std::string(name) + " (needs " + needs + ")");
  };
  add(eg_figure(runs, size), "eg_vs_n", "timeseries.csv");
  add(fcc_height_figure(runs, size), "fcc_vs_height", "fcc_vs_height.csv with particles away from the walls: spheres");
  add(efficiency_figure(runs, size), "efficiency", "efficiency.csv: spheres in the HSP");
  add(defects_figure(runs, size), "defects_vs_nb", "analysis.defect_percent: a known lattice");
  if (figures.empty()) bad_input(where, "the runs hold none of the files the figures are made from");

  // Nothing is replaced without --force; every file is checked before any is written.
  if (fs::exists(out)) {
    if (!fs::is_directory(out)) bad_input("-o", "'" + out + "' exists and is not a folder");
    if (!folder_is_writable(out)) bad_input("-o", "cannot write into '" + out + "': not writable");
    for (const Figure& f : figures) {
      for (const char* ext : {".dat", ".gp", ".png"}) {
        const std::string path = out + "/" + f.name + ext;
        if (fs::exists(path) && !options.force) bad_input("-o", "'" + path + "' exists; use --force to replace it");
      }
    }
  } else {
    fs::path parent = fs::path(out).parent_path();
    if (parent.empty()) parent = ".";
    if (!fs::is_directory(parent)) {
      bad_input("-o", "cannot write '" + out + "': folder '" + parent.string() + "' does not exist");
    }
    if (!folder_is_writable(parent.string())) {
      bad_input("-o", "cannot write '" + out + "': folder '" + parent.string() + "' is not writable");
    }
  }
  fs::create_directories(out);
  for (const Figure& f : figures) {
    write_file_atomically(out + "/" + f.name + ".dat", f.data);
    write_file_atomically(out + "/" + f.name + ".gp", f.script);
  }

  const std::string gnuplot = find_program("gnuplot");
  if (gnuplot.empty()) {
    std::fprintf(stderr,
                 "packsim figures: error: gnuplot is not installed (Debian: apt-get install gnuplot-nox); the data and "
                 "scripts are in %s/: run gnuplot NAME.gp there\n",
                 out.c_str());
    return 1;
  }
  int failures = 0;
  for (const Figure& f : figures) {
    // A failed plot leaves no PNG behind: gnuplot writes it in place, so remove what is there.
    const std::string png = out + "/" + f.name + ".png";
    const std::string error = run_gnuplot(gnuplot, out, f.name + ".gp");
    if (!error.empty()) {
      fs::remove(png);
      std::fprintf(stderr, "packsim figures: error: %s\n", error.c_str());
      ++failures;
      continue;
    }
    std::printf("wrote %s (%s.dat, %s.gp)%s%s\n", png.c_str(), f.name.c_str(), f.name.c_str(),
                f.note.empty() ? "" : ": ", f.note.c_str());
  }
  for (const std::string& s : skipped) std::printf("no %s\n", s.c_str());
  return failures ? 1 : 0;
}

}  // namespace packsim::render
