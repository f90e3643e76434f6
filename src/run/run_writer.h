// RunWriter: the files of a run directory. The time series and the trajectory are appended
// (and flushed) as the run goes, so an interrupted run leaves complete rows and frames;
// packing.dump and summary.json are written atomically at the end.
#pragma once

#include <chrono>
#include <fstream>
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
  // Writes checkpoint.txt when output.checkpoint_interval of wall time has passed.
  void on_checkpoint(const std::function<std::string()>& state) override;
  // Wall time of the run so far, including the sessions before a resume.
  double wall_seconds() const;
  // packing.dump (final frame with the analysis labels as extra columns), the analysis
  // tables, and summary.json.
  void finish(const RunResult& result, const RunInfo& info, const PackingAnalysis& analysis);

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
  void on_batch(const Snapshot& s) override { for (auto* o : observers_) o->on_batch(s); }
  void on_resume(int frames, double t_s) override { for (auto* o : observers_) o->on_resume(frames, t_s); }

 private:
  std::vector<RunObserver*> observers_;
};

}  // namespace packsim
