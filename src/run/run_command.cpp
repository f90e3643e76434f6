#include "run/run_command.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "run/prepare_run.h"
#include "run/progress_line.h"
#include "run/run_directory.h"
#include "run/run_driver.h"
#include "run/run_writer.h"
#include "scenario/scenario_writer.h"

namespace packsim {

namespace {

void describe(const PreparedRun& run) {
  const ScenarioSpec& s = run.spec;
  std::printf("scenario %s: %d %s%s of %.6g m into %s (rim at %.6g m), batches of %d every %.6g s, seed %llu\n",
              s.source_file.c_str(), s.particles.count, to_string(s.particles.shape),
              s.particles.count == 1 ? "" : "s", particle_size_m(s.particles), run.container.kind().c_str(),
              run.container.rim_height_m(), s.feed.batch, s.feed.interval_s,
              static_cast<unsigned long long>(s.seed));
}

}  // namespace

int validate_command(ScenarioSpec spec) {
  const PreparedRun run = prepare_run(std::move(spec));
  describe(run);
  std::printf("ok\n");
  return kExitOk;
}

int run_command(const RunOptions& options, ScenarioSpec spec, const std::atomic<bool>& interrupt) {
  // Everything that can fail on the input fails here, before anything is written.
  const PreparedRun run = prepare_run(std::move(spec));
  const std::string dir = choose_run_directory(options.out, options.scenario_path, options.force);
  const std::string resolved = write_resolved_toml(run.spec);
  create_run_directory(dir, options.force);

  const auto start = std::chrono::steady_clock::now();
  RunWriter writer(dir, run.spec, resolved);
  ProgressLine progress;
  ObserverList observers;
  observers.add(&writer);
  observers.add(&progress);
  const RunResult result = run_simulation(run, observers, &interrupt);
  progress.finish();

  RunInfo info;
  info.resolved_toml = resolved;
  info.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  info.exit_status = result.status == RunStatus::Interrupted ? kExitInterrupted : kExitOk;
  writer.finish(result, info);

  if (result.status == RunStatus::Interrupted) {
    std::fprintf(stderr, "interrupted at t = %.6g s: wrote a consistent packing.dump of the %d particles fed so far\n",
                 result.simulated_s, result.particles);
  }
  std::printf("placed %d of %d particles | simulated %.6g s (%.6g s skipped while idle, %lld steps) | wall %.3g s | %s\n",
              result.particles, run.spec.particles.count, result.simulated_s, result.skipped_s,
              static_cast<long long>(result.steps), info.wall_seconds, to_string(result.status));
  std::printf("files in %s/: packing.dump timeseries.csv summary.json scenario.resolved.toml%s\n", dir.c_str(),
              run.spec.output.trajectory_interval_s > 0 ? " trajectory.dump" : "");
  return info.exit_status;
}

}  // namespace packsim
