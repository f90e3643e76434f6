#include "run/run_directory.h"

#include <filesystem>

#include "run/output_file.h"
#include "scenario/diagnostics.h"

namespace fs = std::filesystem;

namespace packsim {

namespace {

[[noreturn]] void refuse(const std::string& message) {
  Diagnostics d;
  d.error(SourceLoc{"--out", 0, 0, ""}, "--out", message);
  throw InputError{d};
}

// A folder `dir` can be made: the nearest folder that exists on the way to it takes new
// entries (a name under a file, a read-only or virtual file system are bad input, not a
// filesystem error after the run has started).
void check_creatable(const std::string& dir) {
  fs::path ancestor = fs::absolute(dir).parent_path();
  while (!ancestor.empty() && !fs::exists(ancestor) && ancestor != ancestor.root_path()) ancestor = ancestor.parent_path();
  if (!fs::is_directory(ancestor)) refuse("cannot create '" + dir + "': '" + ancestor.string() + "' is not a folder");
  if (!folder_is_writable(ancestor.string())) {
    refuse("cannot create '" + dir + "': folder '" + ancestor.string() + "' is not writable");
  }
}

std::string pick_run_directory(const std::optional<std::string>& out, const std::string& scenario_path, bool force) {
  if (out) {
    if (out->empty()) refuse("expected a folder name (got an empty one)");
    const fs::path p(*out);
    if (!fs::exists(p)) return *out;
    if (!fs::is_directory(p)) refuse("'" + *out + "' exists and is not a directory");
    const bool empty = fs::is_empty(p);
    if (!force && !empty) refuse("output directory '" + *out + "' exists; use --force to replace it");
    if (force && !empty && !is_packsim_run_directory(*out)) {
      refuse("output directory '" + *out + "' exists and does not look like a packsim run " +
             "(no summary.json); refusing to delete it even with --force");
    }
    return *out;
  }
  const std::string base = (fs::path("runs") / fs::path(scenario_path).stem()).string();
  if (!fs::exists(base)) return base;
  for (int n = 2;; ++n) {
    const std::string candidate = base + "." + std::to_string(n);
    if (!fs::exists(candidate)) return candidate;
  }
}

}  // namespace

bool is_packsim_run_directory(const std::string& dir) {
  return fs::exists(fs::path(dir) / "summary.json") || fs::exists(fs::path(dir) / "scenario.resolved.toml");
}

std::string choose_run_directory(const std::optional<std::string>& out, const std::string& scenario_path,
                                 bool force) {
  const std::string dir = pick_run_directory(out, scenario_path, force);
  check_creatable(dir);
  return dir;
}

void create_run_directory(const std::string& dir, bool force) {
  if (force && fs::exists(dir)) fs::remove_all(dir);
  fs::create_directories(dir);
}

}  // namespace packsim
