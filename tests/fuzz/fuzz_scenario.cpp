// Fuzz target: a scenario with --set overrides, read and prepared as `packsim run` does.
// Input: TOML text, optionally followed by a line "%%" and up to 4 lines KEY=VALUE, each
// given to parse_override as one --set argument.
// Expected outcomes: a PreparedRun and its cost estimate, or packsim::InputError (bad input) whose message renders.
// Findings: any other exception, a crash, a hang, a sanitizer report, and a prepared run whose
// resolved scenario (scenario.resolved.toml) does not read back to the same resolved scenario.
#include <string>
#include <vector>

#include "fuzz_support.h"
#include "run/cost_estimate.h"
#include "run/prepare_run.h"
#include "scenario/scenario_reader.h"
#include "scenario/scenario_writer.h"

namespace {

constexpr std::size_t kMaxOverrides = 4;
// Text before "\n%%\n" is the scenario; each line after it one override.
bool split_input(const std::string& input, std::string& text, std::vector<packsim::Override>& overrides) {
  const std::size_t sep = input.find("\n%%\n");
  text = input.substr(0, sep);
  if (sep == std::string::npos) return true;
  std::size_t start = sep + 4;
  while (start < input.size() && overrides.size() < kMaxOverrides) {
    std::size_t end = input.find('\n', start);
    if (end == std::string::npos) end = input.size();
    try {
      overrides.push_back(packsim::parse_override(input.substr(start, end - start)));
    } catch (const packsim::InputError& e) {
      (void)e.diagnostics.render();
      return false;
    }
    start = end + 1;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace packsim;
  std::string text;
  std::vector<Override> overrides;
  if (!split_input(fuzz::as_text(data, size), text, overrides)) return 0;
  std::string resolved;
  try {
    ScenarioSpec spec = read_scenario_text(text, "fuzz.toml", overrides);
    const PreparedRun run = prepare_run(std::move(spec));
    (void)estimate_cost(run);  // what `packsim run` prints before it starts
    resolved = write_resolved_toml(run.spec);
  } catch (const InputError& e) {
    if (e.diagnostics.empty()) fuzz::finding("InputError without a diagnostic");
    (void)e.diagnostics.render();
    return 0;
  }
  // What `packsim run` writes next to its results must run again, unchanged (resume and
  // sweeps read it back).
  std::string again;
  try {
    again = write_resolved_toml(prepare_run(read_scenario_text(resolved, "fuzz.toml")).spec);
  } catch (const InputError& e) {
    fuzz::finding("the resolved scenario does not read back:\n" + e.diagnostics.render() + "\n" + resolved);
  }
  if (again != resolved) fuzz::finding("the resolved scenario changes when read back:\n" + resolved + "\n---\n" + again);
  return 0;
}
