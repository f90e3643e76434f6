// Where a scenario value came from: a file position, or a --set override.
#pragma once

#include <string>

namespace packsim {

struct SourceLoc {
  std::string file;  // scenario path, or "--set" for command-line overrides
  int line = 0;      // 1-based; 0 = unknown
  int column = 0;    // 1-based; 0 = unknown
  std::string text;  // the source line (for the caret), or the KEY=VALUE override
};

}  // namespace packsim
