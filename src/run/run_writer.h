// RunWriter: the files of a run directory. The time series and the trajectory are appended
// (and flushed) as the run goes, so an interrupted run leaves complete rows and frames;
// packing.dump and summary.json are written atomically at the end.
#pragma once

#include <chrono>
#include <fstream>
#include <optional>
#include <string>

#include "analysis/packing_analysis.h"
#include "run/checkpoint_file.h"
#include "run/run_driver.h"

namespace packsim {

struct RunInfo {
  std::string resolved_toml;  // scenario.resolved.toml content
  double wall_seconds = 0;
  int exit_status = 0;
  nlohmann::json extra_sections = nlohmann::json::object();  // more top-level summary.json objects
};

class RunWriter : public RunObserver {
 public:
  // Writes scenario.resolved.toml and opens timeseries.csv (and trajectory.dump). With
  // `resume`, keeps scenario.resolved.toml and cuts the time series and the trajectory back
  // to their length at that checkpoint, then appends.
  RunWriter(std::string dir, const ScenarioSpec& spec, const std::string& resolved_toml,
            const CheckpointFile* resume = nullptr);
  void on_sample(const TimeseriesRow& row) override;
  void on_frame(const Snapshot& snapshot) override;
  // Writes checkpoint.txt when output.checkpoint_interval of wall time has passed, and keeps
  // the pass's state otherwise, so that a stopped run can write its last one (finish).
  void on_checkpoint(const std::function<std::string()>& state) override;
  // The state a new run starts from: its checkpoint until the first pass.
  void on_start(const std::function<std::string()>& state) override;
  // Wall time of the run so far, including the sessions before a resume.
  double wall_seconds() const;
  // packing.dump (final frame with the analysis labels as extra columns), the analysis
  // tables, and summary.json. A stopped run (interrupted) also writes the state of its last
  // checkpoint pass when the file does not hold it yet, so that it can always be resumed.
  void finish(const RunResult& result, const RunInfo& info, const PackingAnalysis& analysis);
  // A run whose state broke (RunStatus::Failed): summary.json with what broke, and the last
  // checkpoint; no packing.dump or tables of the broken state.
  void finish_failed(const RunResult& result, const RunInfo& info);

 private:
  std::string dir_;
  const ScenarioSpec& spec_;
  std::ofstream timeseries_;
  std::ofstream trajectory_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  // Bytes written to each append-only file; kept here because an append-mode stream's
  // position is not its length until it writes.
  std::int64_t timeseries_bytes_ = 0, trajectory_bytes_ = 0;
  double prior_wall_s_ = 0;          // sessions before a resume
  double last_checkpoint_wall_s_ = 0;
  std::optional<CheckpointFile> unwritten_;  // the last checkpoint pass, when newer than the file

  CheckpointFile checkpoint_of(std::string state, double wall_s) const;
  void write_unwritten_checkpoint();
};

// Several observers as one.
class ObserverList : public RunObserver {
 public:
  void add(RunObserver* o) { observers_.push_back(o); }
  void on_sample(const TimeseriesRow& r) override { for (auto* o : observers_) o->on_sample(r); }
  void on_frame(const Snapshot& s) override { for (auto* o : observers_) o->on_frame(s); }
  void on_render_frame(const Snapshot& s) override { for (auto* o : observers_) o->on_render_frame(s); }
  void on_progress(const RunProgress& p) override { for (auto* o : observers_) o->on_progress(p); }
  void on_checkpoint(const std::function<std::string()>& s) override { for (auto* o : observers_) o->on_checkpoint(s); }
  void on_start(const std::function<std::string()>& s) override { for (auto* o : observers_) o->on_start(s); }
  void on_batch(const Snapshot& s) override { for (auto* o : observers_) o->on_batch(s); }
  void on_resume(int frames, double t_s) override { for (auto* o : observers_) o->on_resume(frames, t_s); }

 private:
  std::vector<RunObserver*> observers_;
};

}  // namespace packsim
