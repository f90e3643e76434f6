// summary.json: what ran (program, Bullet version and precision, every resolved setting),
// how it ended, and what it cost. Other tools read these names; keep them.
#pragma once

#include <nlohmann/json.hpp>

#include "run/run_driver.h"
#include "run/run_writer.h"

namespace packsim {

nlohmann::json make_summary(const ScenarioSpec& spec, const RunResult& result, const RunInfo& info);

// The resolved scenario TOML as a JSON object (same keys and values).
nlohmann::json toml_to_json(const std::string& toml_text);

}  // namespace packsim
