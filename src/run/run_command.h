// The `run` and `validate` commands as library calls (the CLI only parses arguments).
#pragma once

#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include "scenario/scenario_reader.h"

namespace packsim {

// Exit statuses shared by every command.
constexpr int kExitOk = 0;
constexpr int kExitInternal = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitInterrupted = 130;

struct RunOptions {
  std::string scenario_path;
  std::optional<std::string> out;
  std::vector<Override> overrides;
  bool force = false;
};

// Runs a scenario (already read into `spec`) into its run directory; prints the closing
// report on stdout. Bad input: the diagnostics on stderr, exit 2, nothing written.
int run_command(const RunOptions& options, ScenarioSpec spec, const std::atomic<bool>& interrupt);

// Checks a scenario without running it; prints what would run.
int validate_command(ScenarioSpec spec);

struct AnalyzeOptions {
  std::string dump_path;                // LAMMPS dump; its last frame is analysed
  std::optional<std::string> json_out;  // also write the analysis object here
  std::optional<std::string> dump_out;  // write the frame with the per-particle labels here
  bool force = false;                   // allow replacing json_out / dump_out
};

// Analyses a packing against the scenario that made it (`spec`: its container and
// particles); prints the summary.json "analysis" object on stdout.
int analyze_command(const AnalyzeOptions& options, ScenarioSpec spec);

}  // namespace packsim
