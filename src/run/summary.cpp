#include "run/summary.h"

#include <sstream>

#include <toml++/toml.h>

#include "scenario/implicit_rules.h"
#include "sim/world.h"

namespace packsim {

nlohmann::json toml_to_json(const std::string& toml_text) {
  std::ostringstream json;
  json << toml::json_formatter{toml::parse(toml_text)};
  return nlohmann::json::parse(json.str());
}

nlohmann::json make_summary(const ScenarioSpec& spec, const RunResult& r, const RunInfo& info) {
  const int version = World::bullet_version();
  nlohmann::json j;
  j["program"] = "packsim";
  j["version"] = PACKSIM_VERSION;
  j["bullet_version"] = std::to_string(version / 100) + "." + std::to_string(version % 100);
  j["bullet_precision"] = World::bullet_precision();
  j["scenario"] = spec.source_file;
  j["seed"] = spec.seed;
  j["status"] = to_string(r.status);
  j["exit_status"] = info.exit_status;
  j["particles"] = r.particles;
  j["particles_requested"] = spec.particles.count;
  j["batches"] = r.batches;
  j["simulated_seconds"] = r.simulated_s;
  j["skipped_seconds"] = r.skipped_s;
  j["steps"] = r.steps;
  j["wall_seconds"] = info.wall_seconds;
  j["effects"] = r.effects;
  j["solver_rows"] = {{"contact", r.solver.contact_rows},
                      {"friction", r.solver.friction_rows},
                      {"rolling_friction", r.solver.rolling_friction_rows},
                      {"solver_calls", r.solver.solver_calls},
                      {"dynamic_body_steps", r.solver.dynamic_body_steps}};
  nlohmann::json types = nlohmann::json::array();
  for (size_t i = 0; i < spec.materials.size(); ++i) {
    types.push_back({{"type", i + 1}, {"material", spec.materials[i].name}});
  }
  j["types"] = types;
  j["freezes"] = r.freezes;
  j["thaws"] = r.thaws;
  j["balanced_holds"] = r.balanced_holds;
  j["balance_kicks"] = r.balance_kicks;
  j["settings"] = toml_to_json(info.resolved_toml);
  j["rules"] = implicit_rules(spec);  // what no key names (scenario/implicit_rules.h)
  j["files"] = {{"packing", "packing.dump"},
                {"timeseries", "timeseries.csv"},
                {"resolved_scenario", "scenario.resolved.toml"}};
  if (spec.output.trajectory_interval_s > 0) j["files"]["trajectory"] = "trajectory.dump";
  return j;
}

}  // namespace packsim
