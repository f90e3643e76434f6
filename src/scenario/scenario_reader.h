// Reads a TOML scenario file into a ScenarioSpec, applying --set overrides first.
// Every value's SourceLoc is recorded in ScenarioSpec::locations under its dotted key.
// Problems (syntax, unknown keys with a suggestion, wrong types) are collected and thrown
// together as InputError. Range checks are not done here: see validate.h.
#pragma once

#include <string>
#include <vector>

#include "scenario/diagnostics.h"
#include "scenario/scenario_spec.h"

namespace packsim {

// One --set KEY=VALUE. VALUE is read as a TOML value (5, 0.5, true, "box", [1,2]); a bare
// word that is not valid TOML is taken as a string, so --set container.kind=box works.
struct Override {
  std::string key;
  std::string value;
};

// Splits "KEY=VALUE"; throws InputError when '=' or the key is missing.
Override parse_override(const std::string& arg);

// Reads and parses a file. Throws InputError (file missing or unreadable, syntax, keys, types).
ScenarioSpec read_scenario(const std::string& path, const std::vector<Override>& overrides = {});

// Same for text already in memory; `name` is used as the file name in messages.
ScenarioSpec read_scenario_text(const std::string& text, const std::string& name,
                                const std::vector<Override>& overrides = {});

// Every dotted key the reader accepts (materials.NAME.* appear as materials.<name>.*).
std::vector<std::string> known_scenario_keys();

}  // namespace packsim
