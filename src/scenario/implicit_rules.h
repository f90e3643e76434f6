// The rules a run applies that no key of its scenario names: stated, so that nothing is changed
// silently. write_resolved_toml() puts them at the head of scenario.resolved.toml, and the
// summary lists them as "rules"; docs/physics.md gives each one's reason.
#pragma once

#include <string>
#include <vector>

#include "scenario/scenario_spec.h"

namespace packsim {

// One sentence per rule that applies to this (resolved) scenario, in a fixed order.
std::vector<std::string> implicit_rules(const ScenarioSpec& spec);

}  // namespace packsim
