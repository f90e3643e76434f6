// Diagnostics: collects every problem found in user input, each with location, key,
// expected and found, so a user fixes all of them in one pass. Rendered like a compiler:
//   scenarios/x.toml:14:12: error: particles.diameter must be > 0 m (got -0.005)
//      diameter = -0.005
//                 ^
#pragma once

#include <string>
#include <vector>

#include "scenario/source_loc.h"

namespace packsim {

struct Diagnostic {
  SourceLoc where;
  std::string key;      // dotted key, may be empty (syntax errors)
  std::string message;  // complete sentence fragment: "must be > 0 m (got -0.005)"
};

class Diagnostics {
 public:
  void error(SourceLoc where, std::string key, std::string message);
  bool empty() const { return errors_.empty(); }
  const std::vector<Diagnostic>& errors() const { return errors_; }
  // All errors, one block each, in the order found.
  std::string render() const;

 private:
  std::vector<Diagnostic> errors_;
};

// Thrown by readers and validators that cannot continue; carries the diagnostics so far.
// The CLI prints render() and exits with status 2.
struct InputError {
  Diagnostics diagnostics;
};

// The closest candidate by edit distance (for "did you mean"), or "" when none is close.
std::string closest_match(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace packsim
