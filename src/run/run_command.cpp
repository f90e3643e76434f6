#include "run/run_command.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "analysis/node_moves.h"
#include "analysis/packing_analysis.h"
#include "run/prepare_run.h"
#include "run/progress_line.h"
#include "run/run_directory.h"
#include "run/run_lock.h"
#include "run/cost_estimate.h"
#include "run/output_file.h"
#include "run/run_driver.h"
#include "io/atomic_file.h"
#include "io/lammps_dump.h"
#include "run/alignment_tracker.h"
#include "run/checkpoint_file.h"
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

// One line of the structure measures a researcher looks at first.
void print_analysis_line(const PackingAnalysis& a) {
  if (a.spheres) {
    std::printf("structure: interior FCC %.1f %% of %d", 100 * a.interior_fcc_fraction, a.interior_count);
    if (a.has_lattice) {
      std::printf(" | %d complete layers, %d vacancies (%.3g %%)", a.complete_layers, a.vacancies, a.defect_percent);
    }
    if (a.packing_efficiency) std::printf(" | e(%d) %.4f", a.complete_layers, *a.packing_efficiency);
    if (a.packing_efficiency_deep) std::printf(" (%.4f allowing for the layer above)", *a.packing_efficiency_deep);
    if (a.eg_fraction) std::printf(" | E_g %.4g of the way from the lower to the upper bound", *a.eg_fraction);
  } else {
    std::printf("structure: aligned %.1f %% within 5 deg, %.1f %% within 10 deg | P4 %.3f",
                100 * a.aligned_fraction_5deg, 100 * a.aligned_fraction_10deg, a.cubatic_p4);
  }
  if (a.bulk_solid_fraction) std::printf(" | bulk solid fraction %.3f", *a.bulk_solid_fraction);
  std::printf(" | max overlap %.3g d | escaped %d\n", a.max_overlap_d, a.escaped);
}

[[noreturn]] void bad_input(const std::string& file, const std::string& key, const std::string& sentence) {
  Diagnostics d;
  d.error_sentence(SourceLoc{file, 0, 0, ""}, key, sentence);
  throw InputError{d};
}

// Every frame of the dump at `path`, oldest first.
std::vector<DumpFrame> read_frames(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) bad_input(path, "", "cannot read packing '" + path + "'");
  std::vector<DumpFrame> frames;
  try {
    frames = read_lammps_dump(in, path);
  } catch (const std::runtime_error& e) {
    // The reader says "path:line: what"; keep the line as the location.
    const std::string what = e.what();
    Diagnostics d;
    SourceLoc where{path, 0, 0, ""};
    std::string sentence = what;
    if (what.rfind(path + ":", 0) == 0) {
      const size_t colon = what.find(':', path.size() + 1);
      if (colon != std::string::npos) {
        where.line = std::atoi(what.substr(path.size() + 1, colon - path.size() - 1).c_str());
        sentence = what.substr(std::min(what.size(), colon + 2));
      }
    }
    d.error_sentence(where, "", sentence);
    throw InputError{d};
  }
  return frames;
}

// Frame `frame` (0-based; the last one when unset) of `frames`, read from `path`.
Snapshot pick_frame(const std::vector<DumpFrame>& frames, const std::string& path, std::optional<int> frame) {
  const int count = int(frames.size());
  if (frame && (*frame < 0 || *frame >= count)) {
    bad_input("--frame", "--frame",
              "--frame " + std::to_string(*frame) + ": '" + path + "' has " + std::to_string(count) + " frame" +
                  (count == 1 ? "" : "s") + ", numbered 0 to " + std::to_string(count - 1));
  }
  Snapshot s = frames[size_t(frame ? *frame : count - 1)].snapshot;
  if (s.particles.empty()) bad_input(path, "", path + ": the packing has zero particles: nothing to analyse");
  return s;
}

// The ideal lattice a trajectory's moves are counted on: the packing analysis's, up to the
// highest particle of any frame.
std::optional<IdealLattice> trajectory_lattice(const std::vector<Snapshot>& frames, const PreparedRun& run) {
  double top_m = run.container.bounds_m().lo.z();
  for (const Snapshot& f : frames) {
    for (const ParticleRecord& p : f.particles) top_m = std::max(top_m, p.position_m.z());
  }
  return packing_lattice(run.spec, run.container, top_m);
}

void check_writable(const std::optional<std::string>& path, bool force, const char* option) {
  if (path) check_output_file(*path, force, option);
}

}  // namespace

int analyze_command(const AnalyzeOptions& options, ScenarioSpec spec) {
  const PreparedRun run = prepare_run(std::move(spec));
  std::vector<DumpFrame> frames = read_frames(options.dump_path);
  const Snapshot packing = pick_frame(frames, options.dump_path, options.frame);
  // The moves need every frame (the analysed one copied out above); otherwise none is kept.
  std::vector<Snapshot> all_frames;
  if (options.moves_out) {
    for (DumpFrame& f : frames) all_frames.push_back(std::move(f.snapshot));
  }
  frames.clear();
  check_writable(options.json_out, options.force, "--json");
  check_writable(options.dump_out, options.force, "--dump");
  check_writable(options.vacancies_out, options.force, "--vacancies");
  check_writable(options.moves_out, options.force, "--moves");
  const PackingAnalysis analysis = analyze_packing(packing, run.spec, run.container);
  for (const auto& [path, option] : {std::pair{options.vacancies_out, "--vacancies"}, {options.moves_out, "--moves"}}) {
    if (path && !analysis.has_lattice) {
      bad_input(option, option,
                std::string(option) + ": container '" + run.container.kind() + "' with " +
                    to_string(run.spec.particles.shape) +
                    "s has no ideal lattice to place particles on (spheres in tetra1..tetra5, cubes in the corner)");
    }
  }
  std::string moves_csv;
  if (options.moves_out) {
    const std::optional<IdealLattice> lattice = trajectory_lattice(all_frames, run);
    moves_csv = node_moves_csv(node_moves(all_frames, *lattice, kOccupyToleranceD));
  }
  const std::string json = analysis_json(analysis).dump(2) + "\n";
  std::fputs(json.c_str(), stdout);
  if (options.json_out) write_file_atomically(*options.json_out, json);
  if (options.dump_out) {
    std::ostringstream dump;
    write_lammps_frame(dump, packing, analysis_columns(analysis));
    write_file_atomically(*options.dump_out, dump.str());
  }
  if (options.vacancies_out) write_file_atomically(*options.vacancies_out, vacancies_csv(analysis.vacancy_list));
  if (options.moves_out) write_file_atomically(*options.moves_out, moves_csv);
  return kExitOk;
}

int validate_command(ScenarioSpec spec) {
  const PreparedRun run = prepare_run(std::move(spec));
  describe(run);
  const CostEstimate cost = estimate_cost(run);
  std::printf("cost: at most %lld steps (stop.time / solver.timestep), roughly %s to %s of wall time on one core\n",
              static_cast<long long>(cost.max_steps), duration_text(cost.wall_low_s).c_str(),
              duration_text(cost.wall_high_s).c_str());
  if (cost.likely_wall_s() > 3600) {
    std::fprintf(stderr, "packsim validate: warning: this run is likely to take more than an hour (about %s)\n",
                 duration_text(cost.likely_wall_s()).c_str());
  }
  std::printf("ok\n");
  return kExitOk;
}

namespace {

// The checkpoint of RUN_DIR, after the checks that make resuming it safe.
CheckpointFile checkpoint_to_resume(const std::string& dir, const ScenarioSpec& spec) {
  const std::string summary_path = dir + "/summary.json";
  if (std::filesystem::exists(summary_path)) {
    std::ifstream in(summary_path);
    const nlohmann::json summary = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
    const std::string status = summary.is_object() ? summary.value("status", "") : "";
    if (status != to_string(RunStatus::Interrupted)) {
      bad_input(summary_path, "", "'" + dir + "' holds a finished run (status \"" + status + "\"): nothing to resume");
    }
  }
  CheckpointFile c;
  try {
    c = read_checkpoint(dir);
    check_resume_state(c.state);
  } catch (const std::exception& e) {  // a number that is none, a section cut short
    bad_input(checkpoint_path(dir), "", e.what());
  }
  // The append-only outputs are cut back to their length at the checkpoint: a length they
  // never had (a hand-edited checkpoint) would extend them with zeros instead.
  for (const auto& [file, bytes] : {std::pair<std::string, std::int64_t>{"timeseries.csv", c.timeseries_bytes},
                                    {"trajectory.dump", c.trajectory_bytes}}) {
    const std::string path = dir + "/" + file;
    const std::int64_t size = std::filesystem::exists(path) ? std::int64_t(std::filesystem::file_size(path)) : 0;
    if (bytes < 0 || bytes > size) {
      bad_input(checkpoint_path(dir), "", "the checkpoint says " + file + " held " + std::to_string(bytes) +
                                              " bytes, but it holds " + std::to_string(size) + ": not this run's checkpoint");
    }
  }
  if (c.program_version != PACKSIM_VERSION) {
    bad_input(checkpoint_path(dir), "", "the checkpoint was written by packsim " + c.program_version +
                                            "; this is packsim " + PACKSIM_VERSION + ", which may not continue it exactly");
  }
  const std::string precision = spec.solver.precision == Precision::Double ? "double" : "float";
  if (c.bullet_precision != precision) {
    bad_input(checkpoint_path(dir), "solver.precision", "the checkpoint was written with " + c.bullet_precision +
                                                            " Bullet but the scenario asks for " + precision);
  }
  return c;
}

}  // namespace

RunOutcome execute_run(const RunOptions& options, ScenarioSpec spec, const std::atomic<bool>& interrupt) {
  // Everything that can fail on the input fails here, before anything is written.
  const PreparedRun run = prepare_run(std::move(spec));
  const bool resuming = options.resume_dir.has_value();
  RunOutcome outcome;
  outcome.dir = resuming ? *options.resume_dir : choose_run_directory(options.out, options.scenario_path, options.force);
  const std::string& dir = outcome.dir;
  // One writer at a time: a folder another run is writing is neither replaced nor resumed.
  refuse_if_being_written(dir);
  const std::optional<CheckpointFile> checkpoint =
      resuming ? std::optional<CheckpointFile>(checkpoint_to_resume(dir, run.spec)) : std::nullopt;
  const std::string resolved = write_resolved_toml(run.spec);
  outcome.resolved_toml = resolved;
  const std::unique_ptr<RunExtension> extension = options.extension ? options.extension(run, dir) : nullptr;
  if (!resuming) create_run_directory(dir, options.force);
  const RunLock lock(dir);

  RunWriter writer(dir, run.spec, resolved, checkpoint ? &*checkpoint : nullptr);
  ProgressLine progress(options.report);
  ObserverList observers;
  observers.add(&writer);
  observers.add(&progress);
  if (extension) observers.add(extension.get());
  if (options.observer) observers.add(options.observer);
  std::optional<AlignmentTracker> alignment;
  if (run.spec.particles.shape == ParticleShape::Cube && run.spec.output.alignment_every > 0) {
    alignment.emplace(dir, run.spec, run.container, resuming);
    observers.add(&*alignment);
    outcome.alignment_tracked = true;
  }
  if (checkpoint && options.report) {
    std::printf("resuming %s from its checkpoint (written after %.6g s of wall time)\n", dir.c_str(),
                checkpoint->wall_seconds);
  }
  outcome.result = run_simulation(run, observers, &interrupt, checkpoint ? &checkpoint->state : nullptr);
  const RunResult& result = outcome.result;
  progress.finish();

  RunInfo info;
  info.resolved_toml = resolved;
  info.wall_seconds = writer.wall_seconds();
  info.exit_status = result.status == RunStatus::Interrupted ? kExitInterrupted : kExitOk;
  outcome.wall_seconds = info.wall_seconds;
  if (result.status == RunStatus::Failed) {
    // Nothing of the broken state is analysed or written; the last checkpoint is kept.
    info.exit_status = outcome.exit_status = kExitInternal;
    writer.finish_failed(result, info);
    return outcome;
  }
  outcome.analysis = analyze_packing(result.final_snapshot, run.spec, run.container);
  if (alignment) {
    alignment->finish(result.final_snapshot, outcome.analysis);
    info.extra_sections["alignment_over_time"] = alignment->summary_json();
  }
  writer.finish(result, info, outcome.analysis);
  if (extension) extension->finish(result);
  // A finished run has nothing to resume; an interrupted one keeps its checkpoint.
  if (result.status != RunStatus::Interrupted) std::filesystem::remove(checkpoint_path(dir));
  outcome.wall_seconds = info.wall_seconds;
  outcome.exit_status = info.exit_status;
  if (extension) outcome.extension_files = extension->files();
  return outcome;
}

int run_command(const RunOptions& options, ScenarioSpec spec, const std::atomic<bool>& interrupt) {
  const int count = spec.particles.count;
  const double trajectory_interval_s = spec.output.trajectory_interval_s;
  const RunOutcome outcome = execute_run(options, std::move(spec), interrupt);
  const RunResult& result = outcome.result;
  const PackingAnalysis& analysis = outcome.analysis;
  if (result.status == RunStatus::Failed) {
    std::fprintf(stderr, "packsim: error: the run broke %s; stopped with nothing written of that state (%s/summary.json "
                 "says so%s)\n", result.failure.c_str(), outcome.dir.c_str(),
                 std::filesystem::exists(checkpoint_path(outcome.dir)) ? "; checkpoint.txt holds the last sound state" : "");
    return outcome.exit_status;
  }
  if (result.status == RunStatus::Interrupted) {
    std::fprintf(stderr,
                 "interrupted at t = %.6g s: wrote a consistent packing.dump of the %d particles fed so far; "
                 "packsim run --resume %s continues the run\n",
                 result.simulated_s, result.particles, outcome.dir.c_str());
  }
  std::printf("placed %d of %d particles | simulated %.6g s (%.6g s skipped while idle, %lld steps) | wall %.3g s | %s\n",
              result.particles, count, result.simulated_s, result.skipped_s,
              static_cast<long long>(result.steps), outcome.wall_seconds, to_string(result.status));
  print_analysis_line(analysis);
  std::printf("files in %s/: packing.dump timeseries.csv summary.json scenario.resolved.toml%s%s%s%s%s%s\n",
              outcome.dir.c_str(), analysis.spheres ? " fcc_vs_height.csv" : "", analysis.hsp ? " efficiency.csv" : "",
              analysis.has_lattice ? " vacancies.csv" : "",
              outcome.alignment_tracked ? " alignment.csv dice_alignment.csv healing.csv" : "",
              trajectory_interval_s > 0 ? " trajectory.dump" : "", outcome.extension_files.c_str());
  return outcome.exit_status;
}

}  // namespace packsim
