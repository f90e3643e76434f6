// Writes a file so that readers see either the old content or the whole new content:
// the text goes to "<path>.partial" first and is renamed over <path> when complete.
#pragma once

#include <string>

namespace packsim {

// Throws std::runtime_error naming the path and the system error.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace packsim
