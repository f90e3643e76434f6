// Running gnuplot (Debian gnuplot-nox), a run-time tool: packsim builds without it.
#pragma once

#include <string>

namespace packsim::render {

// The first executable `name` on the PATH, or "" (shared with the movie's ffmpeg).
std::string find_program(const std::string& name);

// Runs `gnuplot SCRIPT` in `folder` (so the script's relative file names resolve there).
// Returns "" on success, else what went wrong (gnuplot's own messages included).
std::string run_gnuplot(const std::string& gnuplot, const std::string& folder, const std::string& script);

}  // namespace packsim::render
