#include "run/run_writer.h"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "io/atomic_file.h"
#include "io/lammps_dump.h"
#include "run/summary.h"

namespace packsim {

namespace {

std::ofstream open_new(const std::string& path) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  if (!f) throw std::runtime_error("cannot write '" + path + "'");
  return f;
}

// Cuts `path` back to `bytes` (what it held at the checkpoint) and opens it for appending.
std::ofstream reopen_at(const std::string& path, std::int64_t bytes) {
  std::error_code ec;
  std::filesystem::resize_file(path, std::uintmax_t(bytes), ec);
  if (ec) throw std::runtime_error("cannot resume '" + path + "': " + ec.message());
  std::ofstream f(path, std::ios::binary | std::ios::app);
  if (!f) throw std::runtime_error("cannot write '" + path + "'");
  return f;
}

// A write the disk refused (full, a file-size limit, the folder removed) ends the run with
// a clear message (exit 1); what was written before stays: the time series up to its last
// whole row, the last checkpoint (replaced atomically) and any earlier files.
void check_written(const std::ofstream& f, const std::string& path) {
  if (!f) throw std::runtime_error("cannot write '" + path + "': " + std::strerror(errno) + " (the disk may be full)");
}

}  // namespace

RunWriter::RunWriter(std::string dir, const ScenarioSpec& spec, const std::string& resolved_toml,
                     const CheckpointFile* resume)
    : dir_(std::move(dir)), spec_(spec) {
  if (resume) {
    prior_wall_s_ = last_checkpoint_wall_s_ = resume->wall_seconds;
    timeseries_bytes_ = resume->timeseries_bytes;
    trajectory_bytes_ = resume->trajectory_bytes;
    timeseries_ = reopen_at(dir_ + "/timeseries.csv", resume->timeseries_bytes);
    if (spec.output.trajectory_interval_s > 0) trajectory_ = reopen_at(dir_ + "/trajectory.dump", resume->trajectory_bytes);
    return;
  }
  write_file_atomically(dir_ + "/scenario.resolved.toml", resolved_toml);
  timeseries_ = open_new(dir_ + "/timeseries.csv");
  const std::string header = "t_s,particles,kinetic_energy_j,max_speed_m_per_s,eg,awake,steps\n";
  timeseries_ << header << std::flush;
  check_written(timeseries_, dir_ + "/timeseries.csv");
  timeseries_bytes_ = std::int64_t(header.size());
  if (spec.output.trajectory_interval_s > 0) trajectory_ = open_new(dir_ + "/trajectory.dump");
}

double RunWriter::wall_seconds() const {
  return prior_wall_s_ + std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

CheckpointFile RunWriter::checkpoint_of(std::string state, double wall_s) const {
  CheckpointFile c;
  c.program_version = PACKSIM_VERSION;
  c.bullet_precision = spec_.solver.precision == Precision::Double ? "double" : "float";
  c.timeseries_bytes = timeseries_bytes_;
  c.trajectory_bytes = trajectory_bytes_;
  c.wall_seconds = wall_s;
  c.state = std::move(state);
  return c;
}

void RunWriter::on_checkpoint(const std::function<std::string()>& state) {
  const double wall = wall_seconds();
  if (wall - last_checkpoint_wall_s_ < spec_.output.checkpoint_interval_s) {
    // Kept in memory (about 1 KB a body) rather than written: the file is written on a stop.
    unwritten_ = checkpoint_of(state(), wall);
    return;
  }
  timeseries_.flush();
  if (trajectory_.is_open()) trajectory_.flush();
  write_checkpoint(dir_, checkpoint_of(state(), wall));
  unwritten_.reset();
  last_checkpoint_wall_s_ = wall;
}

void RunWriter::on_start(const std::function<std::string()>& state) { unwritten_ = checkpoint_of(state(), 0.0); }

void RunWriter::write_unwritten_checkpoint() {
  if (!unwritten_) return;
  write_checkpoint(dir_, *unwritten_);
  unwritten_.reset();
}

void RunWriter::on_sample(const TimeseriesRow& r) {
  char line[256];
  std::snprintf(line, sizeof line, "%.9g,%d,%.9g,%.9g,%.9g,%d,%lld\n", r.t_s, r.particles,
                r.kinetic_energy_j, r.max_speed_m_per_s, r.eg, r.awake, static_cast<long long>(r.steps));
  timeseries_ << line << std::flush;
  check_written(timeseries_, dir_ + "/timeseries.csv");
  timeseries_bytes_ += std::int64_t(std::strlen(line));
}

void RunWriter::on_frame(const Snapshot& snapshot) {
  // A frame is formatted whole and written in one go, so a killed run leaves whole frames.
  std::ostringstream frame;
  write_lammps_frame(frame, snapshot);
  const std::string text = frame.str();
  trajectory_ << text << std::flush;
  check_written(trajectory_, dir_ + "/trajectory.dump");
  trajectory_bytes_ += std::int64_t(text.size());
}

void RunWriter::finish(const RunResult& result, const RunInfo& info, const PackingAnalysis& analysis) {
  timeseries_.close();
  if (trajectory_.is_open()) trajectory_.close();
  if (result.status == RunStatus::Interrupted) write_unwritten_checkpoint();
  std::ostringstream dump;
  write_lammps_frame(dump, result.final_snapshot, analysis_columns(analysis));
  write_file_atomically(dir_ + "/packing.dump", dump.str());
  if (analysis.spheres) write_file_atomically(dir_ + "/fcc_vs_height.csv", fcc_vs_height_csv(analysis));
  if (analysis.hsp) write_file_atomically(dir_ + "/efficiency.csv", efficiency_csv(analysis));
  if (analysis.has_lattice) write_file_atomically(dir_ + "/vacancies.csv", vacancies_csv(analysis.vacancy_list));
  nlohmann::json summary = make_summary(spec_, result, info);
  summary["analysis"] = analysis_json(analysis);
  for (const auto& [name, section] : info.extra_sections.items()) summary[name] = section;
  write_file_atomically(dir_ + "/summary.json", summary.dump(2) + "\n");
}

void RunWriter::finish_failed(const RunResult& result, const RunInfo& info) {
  timeseries_.close();
  if (trajectory_.is_open()) trajectory_.close();
  write_unwritten_checkpoint();
  nlohmann::json summary = make_summary(spec_, result, info);
  summary["failure"] = result.failure;
  summary["analysis"] = nullptr;
  write_file_atomically(dir_ + "/summary.json", summary.dump(2) + "\n");
}

}  // namespace packsim
