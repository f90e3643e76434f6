#include "io/printable_text.h"

#include <cstdio>

namespace packsim {

namespace {

// Length of the valid UTF-8 sequence starting at text[i] (1 ... 4), or 0 when there is none
// (a stray continuation byte, an overlong or cut sequence, a surrogate, beyond U+10FFFF).
std::size_t utf8_length(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char c = byte(i);
  std::size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
  if (n == 0 || i + n > text.size()) return 0;
  unsigned long code = n == 1 ? c : n == 2 ? (c & 0x1F) : n == 3 ? (c & 0x0F) : (c & 0x07);
  for (std::size_t k = 1; k < n; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
    code = (code << 6) | (byte(i + k) & 0x3F);
  }
  const unsigned long least[] = {0, 0, 0x80, 0x800, 0x10000};
  if (code < least[n] || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return 0;
  return n;
}

// The code point of the valid n-byte sequence at text[i].
unsigned long code_point(std::string_view text, std::size_t i, std::size_t n) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  unsigned long code = n == 1 ? byte(i) : n == 2 ? (byte(i) & 0x1F) : n == 3 ? (byte(i) & 0x0F) : (byte(i) & 0x07);
  for (std::size_t k = 1; k < n; ++k) code = (code << 6) | (byte(i + k) & 0x3F);
  return code;
}

// Code points a terminal acts on rather than shows: C1 controls (CSI, OSC are escapes on
// their own) and the bidirectional overrides that reorder what follows them.
bool is_invisible_control(unsigned long code) {
  return (code >= 0x80 && code <= 0x9F) || code == 0x200E || code == 0x200F || (code >= 0x202A && code <= 0x202E) ||
         (code >= 0x2066 && code <= 0x2069);
}

}  // namespace

std::string printable(std::string_view text, std::size_t max_chars) {
  std::string out;
  std::size_t chars = 0;
  for (std::size_t i = 0; i < text.size();) {
    if (chars == max_chars) return out + "...";
    const std::size_t n = utf8_length(text, i);
    const unsigned char c = static_cast<unsigned char>(text[i]);
    char escaped[16];
    if (n == 0 || (n == 1 && ((c < 0x20 && c != '\t') || c == 0x7F))) {
      std::snprintf(escaped, sizeof escaped, "\\x%02X", unsigned(c));
      out += escaped;
      ++i;
    } else if (n > 1 && is_invisible_control(code_point(text, i, n))) {
      std::snprintf(escaped, sizeof escaped, "\\u%04lX", code_point(text, i, n));
      out += escaped;
      i += n;
    } else {
      out.append(text.substr(i, n));
      i += n;
    }
    ++chars;
  }
  return out;
}

}  // namespace packsim
