// Checks on a file a command is about to write, made before anything is written, so that a
// bad name is bad input (exit 2) rather than a failure after the work (or after printing).
#pragma once

#include <string>

namespace packsim {

// The file can be written: its name ends in `extension` (when given), its folder exists and
// takes new files, and it does not exist unless `force`. Throws InputError naming `option`.
void check_output_file(const std::string& path, bool force, const std::string& option,
                       const std::string& extension = "");

// A file can be created in `folder`: tried by creating and removing a probe file, since
// access(W_OK) says yes to root even on read-only or virtual file systems.
bool folder_is_writable(const std::string& folder);

}  // namespace packsim
