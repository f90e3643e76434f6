// Text forms of scenario values shared by messages and the TOML writer. Numbers are printed
// in the shortest form that reads back to the same double, so a resolved scenario
// reproduces a run bit for bit and messages show what the user typed (0.005, not
// 0.0050000000000000001).
#pragma once

#include <string>

namespace packsim {

// Shortest decimal that strtod() turns back into exactly `x`, in plain notation unless
// that is much longer: "0.005", "2500", "1", "1e6", "1e-7", "0.30000000000000004", "inf",
// "-inf", "nan".
std::string shortest_number(double x);

// A TOML float literal for `x` that reads back exactly: always has a '.', an exponent or
// is inf/nan, so `1.0` stays a float ("1.0", "0.005", "1e-7", "-inf", "nan").
std::string toml_float(double x);

// A TOML basic string literal, quotes included, with ", \ and control characters escaped.
std::string toml_string(const std::string& s);

// A TOML key: bare when it only uses A-Za-z0-9_-, else a quoted string.
std::string toml_key(const std::string& k);

}  // namespace packsim
