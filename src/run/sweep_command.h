// packsim sweep: runs every point of a campaign (run/campaign.h) as its own `packsim run`
// process, `jobs` at a time, and writes OUT/table.csv: one row per point with its varied
// values, seed, how the run ended, its cost and its outcome measures.
//   - A point whose run directory holds a finished summary.json is not run again, so an
//     interrupted sweep continues where it stopped; a point stopped with a checkpoint is
//     resumed (packsim run --resume), any other started point is run again.
//   - --point I runs only point I (a cluster's array task), writes no table; --collect only
//     writes the table from the points that finished.
//   - --emit-slurm FILE writes a Slurm job-array script whose task i runs --point i.
#pragma once

#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include "run/campaign.h"

namespace packsim {

struct SweepOptions {
  std::optional<std::string> campaign_path;  // a campaign file, or:
  std::optional<std::string> scenario_path;  // a scenario with --vary and --seeds
  std::vector<std::string> vary;
  std::vector<std::string> sets;  // KEY=VALUE for every point (after the campaign's [set])
  int seeds = 0;
  std::optional<std::string> out;
  int jobs = 1;
  std::optional<int> point;
  bool collect = false;
  std::optional<std::string> emit_slurm;
  bool force = false;  // --emit-slurm may replace its file
};

int sweep_command(const SweepOptions& options, const std::atomic<bool>& interrupt);

// The table of the points that finished (header and one row each), as written to table.csv.
std::string sweep_table_csv(const Campaign& c);

}  // namespace packsim
