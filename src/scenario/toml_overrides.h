// --set overrides applied to a parsed TOML table, so an override behaves exactly like an
// edit of the file: it can replace a value, create a missing key or table, and is then read,
// type-checked and validated like everything else. Internal to src/scenario.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <toml++/toml.h>

#include "scenario/diagnostics.h"
#include "scenario/scenario_reader.h"

namespace packsim {

// Remembers which nodes came from which override. Each override value is parsed as its own
// small document; every node of that document shares one source-path object, which moves
// with the node into the scenario table (holding the path keeps its address unique).
// Tables an override creates on the way to its key have no source, so they are
// remembered by address.
class OverrideSources {
 public:
  void add_path(std::shared_ptr<const std::string> path, SourceLoc where);
  void add_table(const toml::node* table, SourceLoc where);
  // The override that produced `n`, or nullptr for a node from the file.
  const SourceLoc* find(const toml::node& n) const;

 private:
  std::vector<std::pair<std::shared_ptr<const std::string>, SourceLoc>> paths_;
  std::vector<std::pair<const toml::node*, SourceLoc>> tables_;
};

// The SourceLoc that messages use for an override: file "--set", text "KEY=VALUE".
SourceLoc override_loc(const Override& o);

// Applies `overrides` in order (a later one wins). Malformed keys, or a key whose parent
// is not a table, are added to `diag`.
void apply_overrides(toml::table& root, const std::vector<Override>& overrides,
                     OverrideSources& sources, Diagnostics& diag);

}  // namespace packsim
