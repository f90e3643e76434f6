// Reading a run directory back (the files docs/analysis.md and README.md describe):
// summary.json, timeseries.csv, fcc_vs_height.csv, efficiency.csv. For the figures and the
// report; every problem is bad input naming the file (and line).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace packsim::render {

// A CSV file of numbers with a header line.
struct CsvTable {
  std::string path;
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  // The values of one column; throws InputError naming the file and the columns it has.
  std::vector<double> column(const std::string& name) const;
};

// Throws InputError: missing file, no header, a row with the wrong number of fields or a
// field that is not a number (with its line).
CsvTable read_csv(const std::string& path);

struct RunOutputs {
  std::string dir;
  std::string name;            // the folder's name, for legends
  nlohmann::json summary;      // summary.json
  std::optional<CsvTable> timeseries, fcc_vs_height, efficiency;  // when the run wrote them
  std::string container_kind;  // settings.container.kind
  int batch = 1;               // settings.feed.batch (the paper's N_B)
  long long seed = 0;
  double particle_size_m = 0;  // settings.particles.diameter or .edge
};

// Throws InputError when `dir` is not a folder or holds no summary.json (not a run
// directory), or a file is malformed.
RunOutputs read_run_outputs(const std::string& dir);

// analysis.<key> as a number, or nothing when absent or null.
std::optional<double> analysis_number(const RunOutputs& run, const std::string& key);

}  // namespace packsim::render
