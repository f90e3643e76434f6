// The `run` and `validate` commands as library calls (the CLI only parses arguments).
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "analysis/packing_analysis.h"
#include "run/prepare_run.h"
#include "run/run_driver.h"
#include "scenario/scenario_reader.h"

namespace packsim {

// Exit statuses shared by every command.
constexpr int kExitOk = 0;
constexpr int kExitInternal = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitInterrupted = 130;

// An observer from a library the core does not link (render/: the [render] frames), made by
// a factory the program passes in, so the core stays free of OpenGL.
class RunExtension : public RunObserver {
 public:
  // After the run, before the closing report.
  virtual void finish(const RunResult&) {}
  // Files it wrote, for the report's "files in DIR/:" line: " frames/ movie.mp4".
  virtual std::string files() const { return ""; }
};
// Called after the scenario is prepared and before the run directory `dir` exists; throws
// InputError for a setting it cannot use; returns nullptr when the scenario needs nothing.
using RunExtensionFactory = std::function<std::unique_ptr<RunExtension>(const PreparedRun&, const std::string& dir)>;

struct RunOptions {
  std::string scenario_path;
  std::optional<std::string> out;
  std::vector<Override> overrides;
  bool force = false;
  RunExtensionFactory extension;  // may be empty
  // packsim run --resume RUN_DIR: continue the run in RUN_DIR from its checkpoint.txt; the
  // scenario is RUN_DIR/scenario.resolved.toml (scenario_path names it).
  std::optional<std::string> resume_dir;
  // Also told of the run as it goes (the Python module's progress callback); may be null.
  RunObserver* observer = nullptr;
  // The progress line on a terminal and the "resuming ..." line: off for library callers.
  bool report = true;
};

// What a run left: its directory, how it ended and the analysis of its final packing.
struct RunOutcome {
  std::string dir;
  RunResult result;
  PackingAnalysis analysis;
  double wall_seconds = 0;
  int exit_status = kExitOk;
  bool alignment_tracked = false;  // dice: alignment.csv, dice_alignment.csv, healing.csv
  std::string resolved_toml;       // scenario.resolved.toml
  std::string extension_files;  // " frames/ movie.mp4": what the extension wrote
};

// Runs a scenario (already read into `spec`) into its run directory and writes every file of
// it; prints nothing but the progress line and the "resuming" line (options.report). Bad
// input throws InputError before anything is written.
RunOutcome execute_run(const RunOptions& options, ScenarioSpec spec, const std::atomic<bool>& interrupt);

// Runs a scenario (already read into `spec`) into its run directory; prints the closing
// report on stdout. Bad input: the diagnostics on stderr, exit 2, nothing written.
int run_command(const RunOptions& options, ScenarioSpec spec, const std::atomic<bool>& interrupt);

// Checks a scenario without running it; prints what would run.
int validate_command(ScenarioSpec spec);

struct AnalyzeOptions {
  std::string dump_path;                // LAMMPS dump
  std::optional<int> frame;             // which frame of it, from 0; unset: the last
  std::optional<std::string> json_out;  // also write the analysis object here
  std::optional<std::string> dump_out;  // write the frame with the per-particle labels here
  std::optional<std::string> vacancies_out;  // write vacancies.csv (one row per vacancy) here
  std::optional<std::string> moves_out;      // write the node moves over all frames here
  bool force = false;                   // allow replacing json_out / dump_out / vacancies_out / moves_out
};

// Analyses a packing against the scenario that made it (`spec`: its container and
// particles); prints the summary.json "analysis" object on stdout.
int analyze_command(const AnalyzeOptions& options, ScenarioSpec spec);

}  // namespace packsim
