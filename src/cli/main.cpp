// packsim command line: arguments -> library calls, nothing else.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>

#include "render/commands.h"
#include "run/run_command.h"
#include "run/sweep_command.h"
#include "scenario/scenario_reader.h"
#include "sim/world.h"

namespace {

// Set by SIGINT/SIGTERM; the run loop polls it and ends with a consistent dump.
std::atomic<bool> g_interrupted{false};

void on_signal(int) { g_interrupted.store(true); }

void install_signal_handlers() {
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

// A write past a file-size limit (ulimit -f) fails with EFBIG and is reported, instead of
// SIGXFSZ killing the program with nothing said.
void ignore_file_size_signal() { std::signal(SIGXFSZ, SIG_IGN); }

// Float and double Bullet cannot share a binary: a scenario asking for the other precision
// is handed, with the same arguments, to the sibling program built against it.
[[noreturn]] void hand_to_sibling(const char* precision, char** argv) {
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  const std::string name = std::string(precision) == "double" ? "packsim-double" : "packsim";
  const std::string sibling = (std::filesystem::path(self).parent_path() / name).string();
  execv(sibling.c_str(), argv);
  std::fprintf(stderr, "packsim: error: solver.precision = \"%s\" needs %s next to this program: %s\n", precision,
               sibling.c_str(), std::strerror(errno));
  std::exit(packsim::kExitInternal);
}

std::vector<packsim::Override> parse_overrides(const std::vector<std::string>& sets) {
  std::vector<packsim::Override> overrides;
  for (const std::string& s : sets) overrides.push_back(packsim::parse_override(s));
  return overrides;
}

}  // namespace

int main(int argc, char** argv) {
  ignore_file_size_signal();
  CLI::App app{"packsim: drop spheres and dice into containers with Bullet, and see whether they crystallise.\n"
               "Scenario keys and units: scenarios/README.md."};
  app.set_version_flag("--version", std::string("packsim ") + PACKSIM_VERSION + " (Bullet " +
                                        std::to_string(packsim::World::bullet_version()) + ", " +
                                        packsim::World::bullet_precision() + ")");
  app.require_subcommand(1);

  packsim::RunOptions run_options;
  std::vector<std::string> sets;
  CLI::App* run = app.add_subcommand("run", "Run a scenario and write its run directory.");
  CLI::Option* scenario_option = run->add_option("scenario", run_options.scenario_path, "Scenario file (TOML)");
  CLI::Option* out_option = run->add_option("--out,-o", run_options.out,
                  "Run directory (default: runs/<scenario name>, or .2, .3, ... when taken)");
  CLI::Option* set_option = run->add_option("--set", sets, "Override a scenario key: --set feed.batch=5 (repeatable)");
  CLI::Option* force_option = run->add_flag("--force", run_options.force, "Replace an existing run directory written by packsim");
  CLI::Option* resume_option = run->add_option(
      "--resume", run_options.resume_dir,
      "Continue the run in this directory from its last checkpoint (output.checkpoint_every); "
      "it ends exactly as the run would have without the stop");
  resume_option->excludes(scenario_option)->excludes(out_option)->excludes(set_option)->excludes(force_option);
  run->callback([&] {
    if (!run_options.resume_dir && run_options.scenario_path.empty()) {
      throw CLI::RequiredError("scenario (or --resume RUN_DIR)");
    }
  });

  std::string validate_path;
  std::vector<std::string> validate_sets;
  CLI::App* validate = app.add_subcommand("validate", "Check a scenario file without running it.");
  validate->add_option("scenario", validate_path, "Scenario file (TOML)")->required();
  validate->add_option("--set", validate_sets, "Override a scenario key, as for run");

  packsim::AnalyzeOptions analyze_options;
  std::string analyze_scenario;
  std::vector<std::string> analyze_sets;
  CLI::App* analyze = app.add_subcommand(
      "analyze", "Structure analysis of a packing (a-CNA, lattice defects, packing efficiency, Voronoi, E_g).");
  analyze->add_option("packing", analyze_options.dump_path, "LAMMPS dump (its last frame is analysed)")->required();
  analyze->add_option("--frame", analyze_options.frame,
                      "Analyse this frame instead, numbered from 0 as OVITO does (e.g. of a trajectory.dump)");
  analyze->add_option("--scenario", analyze_scenario, "The scenario that made it (container and particles)")
      ->required();
  analyze->add_option("--set", analyze_sets, "Override a scenario key, as for run");
  analyze->add_option("--json", analyze_options.json_out, "Also write the analysis object to this file");
  analyze->add_option("--dump", analyze_options.dump_out, "Write the frame with per-particle labels for OVITO");
  analyze->add_option("--vacancies", analyze_options.vacancies_out,
                      "Write one CSV row per vacancy: its node, layer, position, and the ids of the particles "
                      "covering it and around it");
  analyze->add_option("--moves", analyze_options.moves_out,
                      "Write one CSV row per move of a particle from one lattice node to another over all the "
                      "frames (e.g. of a trajectory.dump), with whether the node it left was covered and when it "
                      "was filled again");
  analyze->add_flag("--force", analyze_options.force,
                    "Replace existing --json / --dump / --vacancies / --moves files");
  packsim::SweepOptions sweep_options;
  sweep_options.jobs = std::max(1, int(std::thread::hardware_concurrency()));
  std::string sweep_input;
  CLI::App* sweep = app.add_subcommand(
      "sweep", "Run a grid of runs (a campaign file, or a scenario with --vary and --seeds) in parallel and "
               "write one table; finished points are not run again.");
  sweep->add_option("campaign", sweep_input, "Campaign file (TOML: scenario, seeds, [vary], [set]) or, with --vary, a scenario")
      ->required();
  sweep->add_option("--vary", sweep_options.vary, "KEY=v1,v2,... : values of one scenario key (repeatable; with a scenario)");
  sweep->add_option("--seeds", sweep_options.seeds, "Seeds 1..K for every point (with a scenario)");
  sweep->add_option("--set", sweep_options.sets, "Override a scenario key for every point: --set particles.count=500");
  sweep->add_option("--out,-o", sweep_options.out, "Campaign folder (default runs/<campaign name>)");
  sweep->add_option("--jobs,-j", sweep_options.jobs, "Runs at a time (default: the number of cores)");
  sweep->add_option("--point", sweep_options.point, "Run only point I (a cluster array task); writes no table");
  sweep->add_flag("--collect", sweep_options.collect, "Only write table.csv from the points that finished");
  sweep->add_option("--emit-slurm", sweep_options.emit_slurm, "Write a Slurm job-array script (task i runs --point i)");
  sweep->add_flag("--force", sweep_options.force, "Replace an existing --emit-slurm file");
  const auto render_commands = packsim::render::add_commands(app);  // render, figures, landscape, report

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? packsim::kExitOk : packsim::kExitBadInput;
  }

  try {
    if (run->parsed()) {
      if (run_options.resume_dir) run_options.scenario_path = *run_options.resume_dir + "/scenario.resolved.toml";
      run_options.overrides = parse_overrides(sets);
      packsim::ScenarioSpec spec = packsim::read_scenario(run_options.scenario_path, run_options.overrides);
      const char* wanted = packsim::to_string(spec.solver.precision);
      if (std::string(wanted) != packsim::World::bullet_precision()) hand_to_sibling(wanted, argv);
      install_signal_handlers();
      run_options.extension = packsim::render::make_frame_recorder;  // [render] frames, no OpenGL without
      return packsim::run_command(run_options, std::move(spec), g_interrupted);
    }
    if (sweep->parsed()) {
      // A scenario is varied from the command line; anything else is a campaign file.
      (sweep_options.vary.empty() && sweep_options.seeds == 0 ? sweep_options.campaign_path : sweep_options.scenario_path) =
          sweep_input;
      install_signal_handlers();
      return packsim::sweep_command(sweep_options, g_interrupted);
    }
    if (analyze->parsed()) {
      return packsim::analyze_command(analyze_options,
                                      packsim::read_scenario(analyze_scenario, parse_overrides(analyze_sets)));
    }
    if (render_commands->parsed()) return render_commands->run();
    if (validate->parsed()) {
      return packsim::validate_command(packsim::read_scenario(validate_path, parse_overrides(validate_sets)));
    }
  } catch (const packsim::InputError& e) {
    std::cerr << e.diagnostics.render();
    return packsim::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "packsim: error: " << e.what() << "\n";
    return packsim::kExitInternal;
  }
  return packsim::kExitInternal;
}
