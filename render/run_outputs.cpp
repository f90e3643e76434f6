#include "render/run_outputs.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "render/command_input.h"
#include "scenario/diagnostics.h"

namespace packsim::render {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void bad_line(const std::string& path, int line, const std::string& sentence) {
  Diagnostics d;
  d.error_sentence(SourceLoc{path, line, 0, ""}, "", sentence);
  throw InputError{d};
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream s(line);
  std::string f;
  while (std::getline(s, f, ',')) fields.push_back(f);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

}  // namespace

std::vector<double> CsvTable::column(const std::string& name) const {
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (columns[c] != name) continue;
    std::vector<double> v;
    v.reserve(rows.size());
    for (const auto& r : rows) v.push_back(r[c]);
    return v;
  }
  std::string have;
  for (const auto& c : columns) have += (have.empty() ? "" : ",") + c;
  bad_input(path, "expected a column '" + name + "' (the header has: " + have + ")");
}

CsvTable read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) bad_input(path, "cannot read (expected a CSV table)");
  CsvTable t;
  t.path = path;
  std::string line;
  if (!std::getline(in, line) || line.empty()) bad_input(path, "expected a header line of column names (found none)");
  t.columns = split(line);
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    const std::vector<std::string> fields = split(line);
    if (fields.size() != t.columns.size()) {
      bad_line(path, number, "expected " + std::to_string(t.columns.size()) + " fields (found " +
                                 std::to_string(fields.size()) + ")");
    }
    std::vector<double> row;
    for (const std::string& f : fields) {
      std::size_t used = 0;
      double x = 0;
      try {
        x = std::stod(f, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != f.size()) bad_line(path, number, "expected a number (found '" + f + "')");
      row.push_back(x);
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

RunOutputs read_run_outputs(const std::string& dir) {
  if (!fs::is_directory(dir)) bad_input(dir, "expected a run directory (written by packsim run); it does not exist");
  RunOutputs r;
  r.dir = dir;
  r.name = fs::path(dir).lexically_normal().filename().string();
  if (r.name.empty() || r.name == ".") r.name = fs::path(dir).lexically_normal().parent_path().filename().string();
  const std::string summary_path = dir + "/summary.json";
  std::ifstream in(summary_path);
  if (!in) bad_input(dir, "expected a run directory with summary.json (written by packsim run); it has none");
  try {
    r.summary = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    bad_input(summary_path, std::string("expected JSON: ") + e.what());
  }
  try {
    const nlohmann::json& settings = r.summary.at("settings");
    r.container_kind = settings.at("container").at("kind").get<std::string>();
    r.batch = settings.at("feed").value("batch", 1);
    const nlohmann::json& p = settings.at("particles");
    r.particle_size_m = p.value("shape", "sphere") == "cube" ? p.value("edge", 0.0) : p.value("diameter", 0.0);
    r.seed = r.summary.value("seed", 0LL);
  } catch (const nlohmann::json::exception& e) {
    bad_input(summary_path, std::string("expected the settings of a run (settings.container.kind, feed.batch, ...): ") +
                                e.what());
  }
  for (auto [file, slot] : {std::pair{"timeseries.csv", &r.timeseries}, {"fcc_vs_height.csv", &r.fcc_vs_height},
                            {"efficiency.csv", &r.efficiency}}) {
    const std::string path = dir + "/" + file;
    if (fs::exists(path)) *slot = read_csv(path);
  }
  return r;
}

std::optional<double> analysis_number(const RunOutputs& run, const std::string& key) {
  const auto a = run.summary.find("analysis");
  if (a == run.summary.end() || !a->is_object()) return std::nullopt;
  const auto v = a->find(key);
  if (v == a->end() || !v->is_number()) return std::nullopt;
  return v->get<double>();
}

}  // namespace packsim::render
