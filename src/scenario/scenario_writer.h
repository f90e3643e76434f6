// Writes a ScenarioSpec back as TOML with every value used, defaults included, so
// `packsim run scenario.resolved.toml` reproduces the run. Optional values that were not
// given are written as the value they resolve to.
#pragma once

#include <string>

#include "scenario/scenario_spec.h"

namespace packsim {

std::string write_resolved_toml(const ScenarioSpec& spec);

}  // namespace packsim
