// RUN_DIR/checkpoint.txt: what `packsim run --resume RUN_DIR` continues from. It holds the
// run's state at a checkpoint pass (run_simulation's on_checkpoint text) and how long the
// append-only outputs were then, so a resumed run first cuts them back to that length.
// The file is replaced atomically: a run killed at any moment leaves the previous checkpoint
// or the new one, never half of one.
#pragma once

#include <cstdint>
#include <string>

namespace packsim {

struct CheckpointFile {
  std::string program_version;  // PACKSIM_VERSION of the writer
  std::string bullet_precision;  // "float" or "double"
  std::int64_t timeseries_bytes = 0;
  std::int64_t trajectory_bytes = 0;
  double wall_seconds = 0;  // wall time of the run up to the checkpoint (all sessions)
  std::string state;
};

std::string checkpoint_path(const std::string& run_dir);
void write_checkpoint(const std::string& run_dir, const CheckpointFile& checkpoint);
// Throws std::runtime_error naming the file when it is missing or malformed.
CheckpointFile read_checkpoint(const std::string& run_dir);

}  // namespace packsim
