#include "scenario/number_format.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace packsim {

std::string shortest_number(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  // The fewest significant digits that read back exactly (17 always do for a double).
  char buf[400];
  int digits = 1;
  for (; digits < 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*e", digits - 1, x);
    if (std::strtod(buf, nullptr) == x) break;
  }
  std::snprintf(buf, sizeof buf, "%.*e", digits - 1, x);

  // Scientific form as a user writes it: "1e6", "2.5e-7" (no '+', no leading zeros).
  const char* e = std::strchr(buf, 'e');
  const int exponent = std::atoi(e + 1);
  const std::string scientific = std::string(buf, static_cast<std::size_t>(e - buf)) + "e" + std::to_string(exponent);

  // Plain form for everyday magnitudes (2500, 0.005); it rounds at the same digit, so it is
  // the same double. Scientific only when plain is much longer (1e6, 1e-7).
  if (exponent < -7 || exponent > 16) return scientific;
  std::snprintf(buf, sizeof buf, "%.*f", std::max(0, digits - 1 - exponent), x);
  const std::string plain = buf;
  return plain.size() > scientific.size() + 2 ? scientific : plain;
}

std::string toml_float(double x) {
  std::string s = shortest_number(x);
  if (std::isfinite(x) && s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

std::string toml_string(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (c < 0x20 || c == 0x7f) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += static_cast<char>(c);
        }
    }
  }
  return out + "\"";
}

std::string toml_key(const std::string& k) {
  if (k.empty()) return "\"\"";
  for (char c : k) {
    const bool bare = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                      c == '_' || c == '-';
    if (!bare) return toml_string(k);
  }
  return k;
}

}  // namespace packsim
