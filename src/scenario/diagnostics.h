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
  // True when `message` is a whole sentence that names the key itself ("unknown key
  // 'feed.bach'; did you mean 'feed.batch'?"), so text() must not prepend the key.
  bool names_key = false;

  // The error text without location: "particles.diameter must be > 0 m (got -0.005)".
  // A message that already starts with "KEY " is used as it is.
  std::string text() const;
};

class Diagnostics {
 public:
  // `message` follows the key: error(loc, "feed.batch", "must be >= 1 (got 0)").
  void error(SourceLoc where, std::string key, std::string message);
  // `sentence` stands alone (it names the key itself); `key` is kept for callers and tests.
  void error_sentence(SourceLoc where, std::string key, std::string sentence);
  // Appends all of `other`'s errors, in order.
  void append(const Diagnostics& other);
  // Orders errors like a compiler: file errors by line and column, then errors with no
  // line, then --set errors; the order found is kept among equals.
  void sort_by_location();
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

// The closest candidate by edit distance (for "did you mean"), or "" when none is close:
// Levenshtein distance <= max(2, word length / 3), ties going to the earlier candidate.
std::string closest_match(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace packsim
