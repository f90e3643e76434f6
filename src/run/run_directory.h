// The run directory: where a run's files go, chosen so that no user data is lost.
// An explicit --out that exists is refused unless --force; --force replaces only a folder
// that a packsim run wrote (it holds summary.json or scenario.resolved.toml) or an empty
// one. Without --out the run goes to runs/<scenario name>, or .2, .3, ... when taken.
#pragma once

#include <optional>
#include <string>

namespace packsim {

// Decides the folder without touching the disk; throws InputError when it is not allowed.
std::string choose_run_directory(const std::optional<std::string>& out,
                                 const std::string& scenario_path, bool force);

// Creates the folder (and parents), first removing an old run folder when `force`.
void create_run_directory(const std::string& dir, bool force);

bool is_packsim_run_directory(const std::string& dir);

}  // namespace packsim
