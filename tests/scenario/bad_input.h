// Shared by the bad-input tables in scenario_reader_test.cpp and validate_test.cpp: a
// scenario snippet, and the single error it must produce (location, key, message).
#pragma once

#include <gtest/gtest.h>

#include <ostream>
#include <string>

#include "scenario/diagnostics.h"
#include "scenario/scenario_reader.h"
#include "scenario/validate.h"

namespace packsim::test {

struct BadInput {
  const char* name;     // test name suffix
  const char* snippet;  // a whole scenario file; absent keys take their defaults
  int line;             // expected location; 0 = the file with no line
  int column;
  const char* key;      // expected Diagnostic::key
  const char* message;  // expected substring of Diagnostic::text()
};

inline std::ostream& operator<<(std::ostream& os, const BadInput& b) { return os << b.name; }

inline std::string bad_input_name(const testing::TestParamInfo<BadInput>& info) { return info.param.name; }

// Reads (and, when the read succeeds, validates) the snippet; returns every diagnostic.
inline Diagnostics diagnose(const std::string& snippet) {
  try {
    const ScenarioSpec spec = read_scenario_text(snippet, "bad.toml");
    Diagnostics diag;
    validate(spec, diag);
    return diag;
  } catch (const InputError& e) {
    return e.diagnostics;
  }
}

// The snippet gives exactly the one expected error: right key, place, caret text, message.
inline void expect_single_error(const BadInput& b) {
  const Diagnostics diag = diagnose(b.snippet);
  ASSERT_EQ(diag.errors().size(), 1u) << diag.render();
  const Diagnostic& d = diag.errors()[0];
  EXPECT_EQ(d.key, b.key) << diag.render();
  EXPECT_EQ(d.where.file, "bad.toml");
  EXPECT_EQ(d.where.line, b.line) << diag.render();
  EXPECT_EQ(d.where.column, b.column) << diag.render();
  EXPECT_NE(d.text().find(b.message), std::string::npos)
      << "expected \"" << b.message << "\" in: " << d.text();
  // The caret text is the snippet's own line.
  if (b.line > 0) {
    std::string text = b.snippet;
    for (int i = 1; i < b.line; ++i) text = text.substr(text.find('\n') + 1);
    EXPECT_EQ(d.where.text, text.substr(0, text.find('\n')));
  }
}

}  // namespace packsim::test
