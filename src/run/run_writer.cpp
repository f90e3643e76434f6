#include "run/run_writer.h"

#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "io/atomic_file.h"
#include "io/lammps_dump.h"
#include "run/summary.h"

namespace packsim {

namespace {

std::ofstream open_for_append(const std::string& path) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  if (!f) throw std::runtime_error("cannot write '" + path + "'");
  return f;
}

}  // namespace

RunWriter::RunWriter(std::string dir, const ScenarioSpec& spec, const std::string& resolved_toml)
    : dir_(std::move(dir)), spec_(spec) {
  write_file_atomically(dir_ + "/scenario.resolved.toml", resolved_toml);
  timeseries_ = open_for_append(dir_ + "/timeseries.csv");
  timeseries_ << "t_s,particles,kinetic_energy_j,max_speed_m_per_s,eg,awake,steps\n";
  if (spec.output.trajectory_interval_s > 0) trajectory_ = open_for_append(dir_ + "/trajectory.dump");
}

void RunWriter::on_sample(const TimeseriesRow& r) {
  char line[256];
  std::snprintf(line, sizeof line, "%.9g,%d,%.9g,%.9g,%.9g,%d,%lld\n", r.t_s, r.particles,
                r.kinetic_energy_j, r.max_speed_m_per_s, r.eg, r.awake, static_cast<long long>(r.steps));
  timeseries_ << line << std::flush;
}

void RunWriter::on_frame(const Snapshot& snapshot) {
  // A frame is formatted whole and written in one go, so a killed run leaves whole frames.
  std::ostringstream frame;
  write_lammps_frame(frame, snapshot);
  trajectory_ << frame.str() << std::flush;
}

void RunWriter::finish(const RunResult& result, const RunInfo& info, const PackingAnalysis& analysis) {
  timeseries_.close();
  if (trajectory_.is_open()) trajectory_.close();
  std::ostringstream dump;
  write_lammps_frame(dump, result.final_snapshot, analysis_columns(analysis));
  write_file_atomically(dir_ + "/packing.dump", dump.str());
  if (analysis.spheres) write_file_atomically(dir_ + "/fcc_vs_height.csv", fcc_vs_height_csv(analysis));
  if (analysis.hsp) write_file_atomically(dir_ + "/efficiency.csv", efficiency_csv(analysis));
  nlohmann::json summary = make_summary(spec_, result, info);
  summary["analysis"] = analysis_json(analysis);
  write_file_atomically(dir_ + "/summary.json", summary.dump(2) + "\n");
}

}  // namespace packsim
