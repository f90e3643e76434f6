// run_simulation: the time loop of one run. Feeds batches at their times, steps the World,
// samples the time series and trajectory frames, and stops when everything is fed and at
// rest (or at the time limit, or on interrupt). While every body sleeps and nothing in the
// scene depends on time, it jumps straight to the next event instead of stepping idle time.
// It writes no files: a RunObserver receives samples and frames.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "io/snapshot.h"
#include "run/prepare_run.h"
#include "sim/world.h"

namespace packsim {

struct TimeseriesRow {
  double t_s = 0;
  int particles = 0;
  double kinetic_energy_j = 0;
  double max_speed_m_per_s = 0;
  double eg = 0;  // sum of z_i / d (paper Eq. 6), z from the container's lowest point
  int awake = 0;
  std::int64_t steps = 0;
};

struct RunProgress {
  double t_s = 0, t_end_s = 0;
  int fed = 0, total = 0, awake = 0;
  std::int64_t steps = 0;
  double skipped_s = 0;
};

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void on_sample(const TimeseriesRow&) {}
  virtual void on_frame(const Snapshot&) {}
  // Every render.interval of simulated time when the scenario sets it (render/frame_recorder.h).
  virtual void on_render_frame(const Snapshot&) {}
  virtual void on_progress(const RunProgress&) {}
  // Every output.alignment_every batches of dice, just before the next batch is fed: the
  // packing the batch will land on (run/alignment_tracker.h).
  virtual void on_batch(const Snapshot&) {}
  // At every checkpoint pass (output.checkpoint_every batches). `state()` makes the complete
  // state of the run as text, from which run_simulation(..., resume_state) continues exactly;
  // it is made only when called (it is ~1 KB per body), so call it only to keep it.
  virtual void on_checkpoint(const std::function<std::string()>& state) {}
  // Once, before a run that is not resumed feeds anything: the state it starts from, in the
  // form of on_checkpoint's, for a run stopped before its first checkpoint pass.
  virtual void on_start(const std::function<std::string()>& state) {}
  // A resumed run starts at simulated time `t_s`; `render_frames` on_render_frame calls were
  // made before the checkpoint.
  virtual void on_resume(int render_frames, double t_s) {}
};

// Failed: the state broke (a non-finite position or velocity, or kinetic energy far beyond
// what gravity, throws and shaking can have given); RunResult::failure says where.
enum class RunStatus { Settled, TimeReached, TimeLimit, Interrupted, ContainerFull, Failed };
const char* to_string(RunStatus s);

struct RunResult {
  RunStatus status = RunStatus::Settled;
  double simulated_s = 0;
  double skipped_s = 0;  // simulated time jumped over while everything slept
  std::int64_t steps = 0;
  int particles = 0;
  int batches = 0;
  Snapshot final_snapshot;
  std::vector<std::string> effects;
  SolverCounters solver;
  std::int64_t freezes = 0, thaws = 0;  // solver.freeze: bodies frozen and thawed
  // solver.freeze_margin: freeze passes that kept a settled sphere dynamic (balanced)
  std::int64_t balanced_holds = 0;
  std::int64_t balance_kicks = 0;  // solver.balance_kick: kicks given to balanced spheres
  std::string failure;  // RunStatus::Failed: what broke, at which step, in which body
};

// WorldSettings for a prepared scenario: the length unit is the particle size and the
// mass unit the mass of one particle of the first material.
WorldSettings world_settings(const ScenarioSpec& spec);

// With `resume_state` (a text from on_checkpoint), continues from that checkpoint; the result
// is then identical to that of the run that wrote it, had it not been stopped.
RunResult run_simulation(const PreparedRun& run, RunObserver& observer,
                         const std::atomic<bool>* interrupt = nullptr,
                         const std::string* resume_state = nullptr);

// Throws std::runtime_error ("checkpoint: ...") when `resume_state` is not a checkpoint's
// state text (its sections missing or cut short): checked before a resume touches any file.
void check_resume_state(const std::string& resume_state);

// The container's walls, with the scenario's [container] contact material: exact planes for
// a convex container, its triangle mesh otherwise.
void add_container_walls(World& world, const Container& container, const ContainerSpec& spec);

// The current state of every body as a Snapshot.
Snapshot take_snapshot(const World& world, const Container& container, std::int64_t step, double t_s);

}  // namespace packsim
