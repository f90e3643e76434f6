// Runs: the same execute_run as `packsim run` (the same files, byte for byte), on a worker
// thread without the GIL; progress is handed to a Python callable on the calling thread.
#include <atomic>
#include <mutex>

#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include "arrays.h"
#include "bindings.h"
#include "releasing_gil.h"
#include "render/frame_recorder.h"
#include "run/run_command.h"
#include "scenario/scenario_reader.h"
#include "sim/world.h"

namespace packsim::python {

namespace {

// Keeps the latest progress of the run for the calling thread to pass on.
class ProgressRelay : public RunObserver {
 public:
  void on_progress(const RunProgress& p) override {
    std::lock_guard<std::mutex> lock(mutex_);
    latest_ = {p.fed, p.t_s};
    fresh_ = true;
  }
  // The progress since the last call, if any.
  bool take(std::pair<int, double>& out) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!fresh_) return false;
    fresh_ = false;
    out = latest_;
    return true;
  }

 private:
  std::mutex mutex_;
  std::pair<int, double> latest_{0, 0.0};
  bool fresh_ = false;
};

void check_precision(const ScenarioSpec& spec) {
  const std::string wanted = to_string(spec.solver.precision);
  if (wanted != World::bullet_precision()) {
    Diagnostics d;
    auto where = spec.locations.find("solver.precision");
    d.error(where != spec.locations.end() ? where->second : SourceLoc{spec.source_file, 0, 0, ""}, "solver.precision",
            "is \"" + wanted + "\", but this module is built against " + World::bullet_precision() +
                " Bullet (float and double Bullet cannot share a process); packsim.run hands such a "
                "scenario to the packsim-" + wanted + " program");
    throw InputError{d};
  }
}

py::dict run_into(RunOptions options, ScenarioSpec spec, const std::function<void(int, double)>& progress) {
  check_precision(spec);
  const std::string source_file = spec.source_file;
  ProgressRelay relay;
  options.observer = &relay;
  options.report = false;
  options.extension = render::make_frame_recorder;  // [render] frames, as the CLI writes them
  std::atomic<bool> interrupt{false};
  std::pair<int, double> seen{-1, -1.0};
  auto pass_on = [&] {
    std::pair<int, double> p;
    if (progress && relay.take(p) && p != seen) {
      seen = p;
      progress(p.first, p.second);
    }
  };
  RunOutcome outcome = run_releasing_gil(
      [&options, &spec, &interrupt] { return execute_run(options, std::move(spec), interrupt); }, interrupt, pass_on);
  if (outcome.result.status == RunStatus::Failed) {
    throw std::runtime_error("the run in " + outcome.dir + " broke " + outcome.result.failure +
                             "; nothing of that state was written (summary.json says so)");
  }
  const std::pair<int, double> last{outcome.result.particles, outcome.result.simulated_s};
  if (progress && last != seen) progress(last.first, last.second);
  py::dict d;
  d["dir"] = outcome.dir;
  d["status"] = std::string(to_string(outcome.result.status));
  d["exit_status"] = outcome.exit_status;
  d["frame"] = frame_dict(outcome.result.final_snapshot, analysis_columns(outcome.analysis));
  d["analysis_json"] = analysis_json(outcome.analysis).dump();
  d["resolved_toml"] = outcome.resolved_toml;
  d["source_file"] = source_file;
  return d;
}

}  // namespace

void add_run(py::module_& m) {
  m.def(
      "run",
      [](const NativeScenario& scenario, const std::string& out, bool force,
         const std::function<void(int, double)>& progress) {
        RunOptions options;
        options.scenario_path = scenario.spec.source_file;
        options.out = out;
        options.force = force;
        return run_into(options, scenario.spec, progress);
      },
      py::arg("scenario"), py::arg("out"), py::arg("force"), py::arg("progress"));
  m.def(
      "resume",
      [](const std::string& dir, const std::function<void(int, double)>& progress) {
        RunOptions options;
        options.resume_dir = dir;
        options.scenario_path = dir + "/scenario.resolved.toml";
        return run_into(options, read_scenario(options.scenario_path), progress);
      },
      py::arg("dir"), py::arg("progress"));
}

}  // namespace packsim::python
